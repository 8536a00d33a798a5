#pragma once
// The DesignJudge across an uncertain study's scenarios: a RobustJudge's outcomes as
// judgements, its objective value the statistic across the scenarios, and for an observer the
// design's statistics on the Pareto axes.

#include <array>
#include <optional>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/axis_statistics.hpp"
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/scenario_set.hpp"

namespace drivesweep {

class ScenarioJudge final : public DesignJudge {
 public:
  // Refers to all three: keep them alive (RobustJudge's preconditions).
  ScenarioJudge(const Study& study, const Evaluator& evaluator, const ScenarioSet& scenarios);

  // A full batch without an observer runs side by side (RobustJudge::judge_batch); with one,
  // design by design, each design's statistics on the Pareto axes read after it.
  void judge_batch(std::span<const Design> designs, std::span<const BeltFits> belts,
                   std::span<Judgement> out) override;
  [[nodiscard]] Judgement judge_each_scenario(const Design& d,
                                              const ScenarioListener& hear) override;
  [[nodiscard]] RankKey rank_key_of(const Design& d, const Metrics&, double objective,
                                    double secondary) const override {
    return robust_.rank_key(d, {{}, objective, secondary});
  }
  void add_spread(Candidate& c) override;
  [[nodiscard]] bool judges_nominal_metrics() const noexcept override { return false; }
  [[nodiscard]] std::uint64_t scenario_count() const noexcept override {
    return robust_.scenario_count();
  }
  void show_pareto_statistics() override;
  void stop_on(const std::atomic<bool>* stop) noexcept override { robust_.stop_on(stop); }
  [[nodiscard]] bool interrupted() const noexcept override { return robust_.interrupted(); }

 private:
  // The judgement of design d from its outcome (its rank key when feasible).
  [[nodiscard]] Judgement judgement_of(const Design& d, const RobustOutcome& o) const noexcept;

  const Study& study_;
  RobustJudge robust_;
  std::optional<AxisStatistics> axes_;  // set by show_pareto_statistics
  std::array<RobustOutcome, kBatchLanes> outcomes_{};
  std::array<Metrics, kBatchLanes> shown_;  // a batch's statistics on the Pareto axes
};

}  // namespace drivesweep
