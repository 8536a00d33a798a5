#pragma once
// The DesignJudge at the nominal values: the Evaluator's verdict and rank key from a design's
// metrics, kBatchLanes designs at a time through the batch kernel (with the belts the geometric
// check fitted), its objective value the objective metric's.

#include <array>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"

namespace drivesweep {

class NominalJudge final : public DesignJudge {
 public:
  // Refers to both: keep them alive.
  NominalJudge(const Study& study, const Evaluator& evaluator) noexcept;

  void judge_batch(std::span<const Design> designs, std::span<const BeltFits> belts,
                   std::span<Judgement> out) override;
  [[nodiscard]] Judgement judge_each_scenario(const Design& d,
                                              const ScenarioListener& hear) override;
  [[nodiscard]] RankKey rank_key_of(const Design&, const Metrics& nominal_metrics, double,
                                    double) const override {
    return evaluator_.rank_key(nominal_metrics);
  }
  void add_spread(Candidate&) override {}
  [[nodiscard]] bool judges_nominal_metrics() const noexcept override { return true; }
  [[nodiscard]] std::uint64_t scenario_count() const noexcept override { return 0; }
  void show_pareto_statistics() override {}
  void stop_on(const std::atomic<bool>*) noexcept override {}
  [[nodiscard]] bool interrupted() const noexcept override { return false; }

 private:
  // The judgement of a design whose evaluation (metrics and verdict) is e.
  [[nodiscard]] Judgement judgement_of(const Evaluation& e) const noexcept;

  const Study& study_;
  const Evaluator& evaluator_;
  bool has_then_ = false;  // the study names a "then" metric
  std::array<Evaluation, kBatchLanes> evaluations_;
};

}  // namespace drivesweep
