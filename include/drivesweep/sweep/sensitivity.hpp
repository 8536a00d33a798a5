#pragma once
// Sensitivity of the ranked designs to the study's uncertain parameters (the spec's Section
// 11.2 says efficiency, speed factor and friction were never measured): each of the top N
// designs is evaluated again, the model run once, with one parameter at its low and then its
// high value, the others as designed, and ranked among the top N there.
//
// Ranking at a changed value: the designs that still meet every constraint first, then those
// that no longer do; within each, by the rank key (the objective, then the secondary
// objective), ties by the nominal rank. Objectives within kSensitivityTieTolerance of each other
// (relative) tie: such designs keep their nominal order, so a change below it is no rank change.
// Worst case: the worst objective over the nominal value and every changed value, and the
// worst rank over them (one parameter at a time; corners are not combined).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/candidate.hpp"
#include "drivesweep/sweep/verdict.hpp"

namespace drivesweep {

// The relative difference in the objective below which two designs at a changed value tie.
inline constexpr double kSensitivityTieTolerance = 1e-5;

// One design at one changed parameter value.
struct SensitivityCase {
  const ParameterInfo* parameter = nullptr;
  double value = 0;
  Metrics metrics;                      // at that value, always computed
  Verdict verdict = Verdict::feasible;  // the first constraint the changed design fails
  double objective = 0;                 // metrics[objective]
  std::size_t rank = 0;                 // 1-based, among the top N at that value
};

struct SensitivityRow {
  std::size_t rank = 0;  // the nominal rank
  std::uint64_t grid_index = 0;
  double objective = 0;                  // nominal
  std::vector<SensitivityCase> cases;    // per range: low, then high; in the ranges' order
  double worst_objective = 0;            // over the nominal and every case
  std::size_t worst_objective_case = 0;  // index into cases, or cases.size() for the nominal
  std::size_t worst_rank = 0;            // over the nominal rank and every case
};

struct SensitivityTable {
  std::vector<SensitivityRange> ranges;
  std::vector<SensitivityRow> rows;  // one per candidate, best first
};

// Precondition: the study has an objective; candidates are a run's, best first.
[[nodiscard]] SensitivityTable compute_sensitivity(const Study& study,
                                                   const std::vector<Candidate>& candidates);

}  // namespace drivesweep
