#pragma once
// The one way a run judges a design on the constraints checked on its metrics (the limits and
// whether the objective is reached; the caller has checked the ones before the metrics): its
// verdict, the key it ranks by and its objective value. Two judges implement it: the
// NominalJudge, at the nominal values (the Evaluator, kBatchLanes designs through the batch
// kernel), and the ScenarioJudge, across an uncertain study's scenarios (a RobustJudge), whose
// objective value is the statistic across them. StudyEvaluation gives each thread its own; the
// grid walk, the pruned plan, the search's problem and final check and the baseline call it.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/sweep/candidate.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/rank_key.hpp"
#include "drivesweep/sweep/verdict.hpp"

namespace drivesweep {

// What a judge gives one design.
struct Judgement {
  Rejection rejection;  // its verdict
  RankKey key;          // where it ranks (set when feasible)
  // The objective's value, across the scenarios its statistic (set when feasible), and the
  // "then" metric's likewise (set when feasible and the study names one).
  double objective = 0;
  double secondary = 0;
  // What an observer is shown of a feasible design: its metrics, or across the scenarios its
  // statistics on the Pareto axes when the judge streams them (null otherwise). Valid until the
  // judge's next call.
  const Metrics* shown = nullptr;
  // Its metrics at the nominal values, when the judge computed them (the nominal judge's; null
  // across the scenarios). Valid until the judge's next call.
  const Metrics* nominal_metrics = nullptr;
};

class DesignJudge {
 public:
  DesignJudge() = default;
  DesignJudge(const DesignJudge&) = delete;
  DesignJudge& operator=(const DesignJudge&) = delete;
  virtual ~DesignJudge() = default;

  // out[l] for designs[l], up to kBatchLanes designs that met the constraints checked before the
  // metrics; belts[l] are designs[l]'s as geometric_verdict fitted them.
  virtual void judge_batch(std::span<const Design> designs, std::span<const BeltFits> belts,
                           std::span<Judgement> out) = 0;
  // judge_batch of one design.
  [[nodiscard]] Judgement judge(const Design& d, const BeltFits& belts) {
    Judgement j;
    judge_batch(std::span(&d, 1), std::span(&belts, 1), std::span(&j, 1));
    return j;
  }

  // Hears a scenario: the design with the scenario's values, and its metrics (belt metrics set).
  using ScenarioListener = std::function<void(const Design&, const Metrics&)>;
  // judge, telling `hear` every scenario in order (the nominal judge its one design at the
  // nominal values); the objective value is set whatever the verdict (not finite where it is not
  // reached). For the search, which reads every scenario's metrics.
  [[nodiscard]] virtual Judgement judge_each_scenario(const Design& d,
                                                      const ScenarioListener& hear) = 0;
  // Where a feasible design ranks given what a judgement of it kept: its nominal metrics, its
  // objective value and its "then" metric's (a search's point, judged earlier).
  [[nodiscard]] virtual RankKey rank_key_of(const Design& d, const Metrics& nominal_metrics,
                                            double objective, double secondary) const = 0;
  // Gives a ranked design its spread across the scenarios and, once show_pareto_statistics has
  // been called, its statistics on the Pareto axes (nothing at the nominal values).
  virtual void add_spread(Candidate& c) = 0;

  // Whether a design's verdict and rank key follow from its metrics at the nominal values, as
  // Evaluator::judge and Evaluator::rank_key give them: then designs whose motion is the same
  // share them, and the pruned plan and the buildable search compute that motion once for all of
  // them.
  [[nodiscard]] virtual bool judges_nominal_metrics() const noexcept = 0;
  // The scenarios each design is judged in (0 at the nominal values).
  [[nodiscard]] virtual std::uint64_t scenario_count() const noexcept = 0;
  // From now on each judged design's statistics on the Pareto axes are computed for an observer
  // (Judgement::shown); the nominal judge shows the metrics anyway.
  virtual void show_pareto_statistics() = 0;
  // From now on a judge across scenarios polls `stop` (may be null) between batches of them and
  // gives up once it is set: interrupted() then says that the last call's judgements stand for
  // nothing.
  virtual void stop_on(const std::atomic<bool>* stop) noexcept = 0;
  [[nodiscard]] virtual bool interrupted() const noexcept = 0;
};

}  // namespace drivesweep
