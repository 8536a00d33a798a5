#pragma once
// How one run judges designs, built once per run from the study: the nominal judge (the
// Evaluator: the constraints checked before the metrics, then the metrics, the limits and the
// objective) and, in an uncertain study, the scenarios every design is judged in, from which
// each thread takes its own judge across them (RobustJudge). The grid walk, the pruned plan, the
// search's final check and the baseline are its callers, and what they judged travels to the
// outputs in their results; another kind of judgement would join these two here.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/baseline_standing.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {

// A study's baseline judged: where it stands, and the place a feasible one takes in the ranking
// (its rank key and grid index, or one past every grid index when it is not a grid design, so
// that the grid designs it ties with rank first).
struct BaselineJudgement {
  BaselineStanding standing;
  std::optional<RankedIndex> place;
};

class StudyEvaluation {
 public:
  explicit StudyEvaluation(const Study& study);  // refers to the study: keep it alive
  StudyEvaluation(const StudyEvaluation&) = delete;
  StudyEvaluation& operator=(const StudyEvaluation&) = delete;

  [[nodiscard]] const Study& study() const noexcept { return study_; }
  [[nodiscard]] const Evaluator& nominal() const noexcept { return evaluator_; }
  [[nodiscard]] bool across_scenarios() const noexcept { return scenarios_.has_value(); }
  // Precondition: across_scenarios().
  [[nodiscard]] const ScenarioSet& scenarios() const noexcept { return *scenarios_; }
  // A judge across the scenarios for one thread (null in a study without uncertainty).
  [[nodiscard]] std::unique_ptr<RobustJudge> judge_across_scenarios() const;

  // The baseline (precondition: the study names one), at the nominal values with its metrics
  // computed whatever its verdict; in an uncertain study, if it meets the constraints checked
  // before the metrics, its verdict across the scenarios and, when it passes, its objective the
  // statistic (its metrics stay the nominal ones).
  [[nodiscard]] BaselineJudgement baseline(std::optional<std::uint64_t> grid_index) const;

 private:
  const Study& study_;
  Evaluator evaluator_;
  std::optional<ScenarioSet> scenarios_;
};

}  // namespace drivesweep
