#pragma once
// What the design-review output adds to a run's ranked table, computed from the run: the Pareto
// front, the sensitivity table and the heat map, each present when the study asks for it
// ("report" block, or --plots for the heat map). A run builds it once and passes it to every
// file that shows it: results.json, pareto.csv, plot-data.json and report.md.

#include <optional>
#include <vector>

#include "drivesweep/report/feasible_sample.hpp"
#include "drivesweep/report/objective_maps.hpp"
#include "drivesweep/report/pareto_front.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sensitivity.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

struct DesignReview {
  std::optional<ParetoFront> pareto;            // Pareto metrics listed and the sweep streamed
  std::optional<SensitivityTable> sensitivity;  // the study lists sensitivity ranges
  std::optional<HeatMap> heat_map;              // plots asked for and two swept parameters
  std::vector<FeasibleSample::Entry> sample;    // plots and a Pareto front asked for
  // With a Pareto front: each ranked design's values as the front compares them (its metrics,
  // or an uncertain study's statistics across the scenarios), in rank order.
  std::vector<Metrics> ranked_values;
};

// Deterministic: the same for any number of threads. Gathers what the run computed (its
// observer's front and maps, its sensitivity table); judges nothing. Precondition: the run's
// observer (if any) was made by review_observer_factory(study).
[[nodiscard]] DesignReview make_design_review(const Study& study, const SweepResult& result);

}  // namespace drivesweep
