#pragma once
// How one run judges designs, built once per run from the study: the nominal judge's rules (the
// Evaluator: the constraints checked before the metrics, then the metrics, the limits and the
// objective) and, in an uncertain study, the scenarios every design is judged in. Each thread
// takes its own DesignJudge from it (make_judge: across the scenarios in an uncertain study, at
// the nominal values otherwise); the grid walk, the pruned plan, the search's problem and final
// check and the baseline call that judge, and what they judged travels to the outputs in their
// results. Another kind of judgement would be a third DesignJudge made here.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/baseline_standing.hpp"
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"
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

  // The run's study judged at the nominal values alone, as nominal_study(study) would be: no
  // scenarios and no baseline. Its Evaluator is a copy of this one's (a few pointers into the
  // same study): the Evaluator reads neither the uncertainty, the objective's statistic, the
  // limits' probabilities nor the baseline, the four things nominal_study drops, so it judges
  // as one built from the nominal study. Refers to the study: keep it alive.
  [[nodiscard]] static StudyEvaluation nominal_view(const StudyEvaluation& run) {
    return StudyEvaluation(run, NominalView{});
  }

  [[nodiscard]] const Study& study() const noexcept { return study_; }
  [[nodiscard]] const Evaluator& nominal() const noexcept { return evaluator_; }
  [[nodiscard]] bool across_scenarios() const noexcept { return scenarios_.has_value(); }
  // Precondition: across_scenarios().
  [[nodiscard]] const ScenarioSet& scenarios() const noexcept { return *scenarios_; }
  // A judge for one thread: across the scenarios in an uncertain study (a ScenarioJudge), at the
  // nominal values otherwise (a NominalJudge). Refers to this evaluation: keep it alive.
  [[nodiscard]] std::unique_ptr<DesignJudge> make_judge() const;

  // Whether the run judges a baseline (the study names one; never in the nominal view).
  [[nodiscard]] bool has_baseline() const noexcept { return judges_baseline_; }
  // The baseline (precondition: has_baseline()), at the nominal values with its metrics
  // computed whatever its verdict; if it meets the constraints checked before the metrics, its
  // verdict from the run's judge and, when it passes, its objective the judge's (across the
  // scenarios the statistic; its metrics stay the nominal ones).
  [[nodiscard]] BaselineJudgement baseline(std::optional<std::uint64_t> grid_index) const;

 private:
  struct NominalView {};
  StudyEvaluation(const StudyEvaluation& run, NominalView) noexcept
      : study_(run.study_), evaluator_(run.evaluator_), judges_baseline_(false) {}

  const Study& study_;
  Evaluator evaluator_;
  std::optional<ScenarioSet> scenarios_;
  bool judges_baseline_ = false;
};

}  // namespace drivesweep
