#pragma once
// Judges one design across an uncertain study's scenarios (the same scenarios for every design):
// its verdict, the statistic of its objective it ranks by, and the spread the report shows. The
// scenarios of a design go through compute_scenario_metrics_batch kBatchLanes at a time (a lone
// last one through compute_metrics, which costs less than a batch and gives the same bits),
// their metrics read from the lanes' columns (a Metrics per scenario only for whoever needs one:
// the belt metrics, the Pareto axes, an observer); what is kept
// is streamed per design (running sums and extremes, and the design's own objective values when
// a percentile needs them: one value per scenario, reused from design to design).
//
// A design passes when every limit holds in every scenario, or, for a limit with a
// "probability", in at least that share of them (the count of scenarios in which it holds and
// the objective is reached, divided by the number of scenarios, at least the probability); a
// scenario in which the objective is not reached fails such a limit, and counts as the worst
// objective value there is (RobustStatistic). A scenario whose match is unreachable, where a
// limit reads the match's metrics, counts as one in which the objective is not reached (and that
// limit as held: it has nothing to judge), as at the nominal values (reads_unreachable_match).
// Then the design is ranked by the statistic, which must be finite (else it is counted as
// unreachable); a tie on it goes to the same statistic of the objective's "then" metric, where
// the study names one.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/axis_statistics.hpp"
#include "drivesweep/sweep/candidate.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/rank_key.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/scenario_tally.hpp"

namespace drivesweep {

struct RobustOutcome {
  Rejection rejection;   // its verdict, from the limits and the statistic
  double statistic = 0;  // the statistic (set when feasible)
  // The same statistic of the objective's "then" metric (set when feasible and the study names
  // one), in a scenario that does not reach the objective or cannot compute it the worst value.
  double secondary = 0;
};

// The pNN percentile of values by nearest rank (RobustStatistic), sorted or not: value number
// ceil(NN / 100 * S) counted from the smallest, or from the largest when `from_largest` (a
// maximised metric's best end, so that p100 is its worst). `values` is reordered.
// Precondition: values is not empty and 0 < percentile <= 100.
[[nodiscard]] double nearest_rank_percentile(std::vector<double>& values, double percentile,
                                             bool from_largest = false);

class RobustJudge {
 public:
  // Refers to all three: keep them alive. Precondition: the study has an uncertainty block and
  // an objective (with its statistic set, as the loader does), and `scenarios` is its set.
  RobustJudge(const Study& study, const Evaluator& evaluator, const ScenarioSet& scenarios);

  // The verdict of design d (which met the geometric constraints) across the scenarios.
  [[nodiscard]] RobustOutcome judge(const Design& d);
  // out[l] = judge(designs[l]) for up to kBatchLanes designs. A full batch runs its designs side
  // by side, one scenario at a time in every lane (no lane left idle by a last, partial batch of
  // scenarios), when the scenarios are tabled and no one needs a scenario's Metrics (belt
  // metrics, an observer, Pareto axes); otherwise design by design.
  void judge_batch(std::span<const Design> designs, std::span<RobustOutcome> out);
  // Where a feasible design with this outcome ranks: the statistic's objective key, then the
  // secondary objective: the "then" metric's statistic where the study names one, else the
  // nominal design's wheel-speed mismatch (a geometric value).
  [[nodiscard]] RankKey rank_key(const Design& d, const RobustOutcome& outcome) const noexcept;
  // Its spread (what judge looks at, and p10, p90 and the share of scenarios met).
  [[nodiscard]] RobustSpread spread(const Design& d);
  // The statistic of the design last judged by judge or spread, whatever its verdict (not
  // finite where a scenario it reads is not reached).
  [[nodiscard]] double last_statistic();

  // Hears every scenario judge and spread compute, in scenario order: the design with the
  // scenario's values and its metrics.
  using ScenarioObserver = std::function<void(const Design&, const Metrics&)>;
  void observe_scenarios(ScenarioObserver observer) { observer_ = std::move(observer); }
  // From now on each judged design's scenario metrics also go to `axes` (keep it alive).
  void stream_to(AxisStatistics& axes) noexcept;
  // From now on judge and judge_batch poll `stop` (may be null) between batches of scenarios
  // and give up once it is set: interrupted() then says that their outcomes stand for nothing.
  void stop_on(const std::atomic<bool>* stop) noexcept { stop_ = stop; }
  // The scenarios each design is judged in.
  [[nodiscard]] std::uint64_t scenario_count() const noexcept { return scenarios_.size(); }
  // Whether the last judge or judge_batch was cut short by the stop flag (a batch's outcomes
  // then stand for nothing, every one of them).
  [[nodiscard]] bool interrupted() const noexcept { return interrupted_; }

 private:
  // Computes design d's metrics in every scenario, in scenario order, into stats_, with its
  // objective values when `keep_values` (the worst value there is where it is not reached).
  void run_scenarios(const Design& d, bool keep_values);
  // Writes scenarios begin to begin + kBatchLanes - 1's values into `out` (one per uncertain
  // parameter), lane by lane (the lanes past the last scenario get its values).
  void write_lane_values(std::uint64_t begin,
                         std::span<ScenarioLanes::LaneValues> out) const noexcept;
  // The batch's values from scenario `begin` on (a multiple of kBatchLanes): tabled or drawn.
  [[nodiscard]] std::span<const ScenarioLanes::LaneValues> lane_values(
      std::uint64_t begin) noexcept;
  // Whether someone needs each scenario as a design and its Metrics, not only its columns'
  // values: the belt metrics, an observer, the Pareto axes.
  [[nodiscard]] bool needs_scenario_metrics() const noexcept {
    return reads_belts_ || observer_ || axes_ != nullptr;
  }
  // The statistic, and the verdict, of a design's scenarios (values reordered).
  [[nodiscard]] double statistic(ScenarioStats& stats) const;
  [[nodiscard]] RobustOutcome outcome(ScenarioStats& stats) const;
  // The statistic of values tallied for a metric minimised or maximised.
  [[nodiscard]] double statistic_of(double sum, double min, double max, std::vector<double>& values,
                                    bool values_kept, bool maximize) const;

  const Study& study_;
  const Evaluator& evaluator_;
  const ScenarioSet& scenarios_;
  RobustStatistic statistic_;
  bool maximize_ = false;
  const ThenObjective* then_ = nullptr;  // the study's tie-break, if it names one
  // Of the last full judge_batch, design by design; stats_[0] also of the last run_scenarios.
  std::array<ScenarioStats, kBatchLanes> stats_;
  // The uncertain parameters' fields of Design (by number), and their values batch by batch
  // (kBatchLanes scenarios at a time, one LaneValues per parameter; empty when that table would
  // pass kMaxTabledValues: then they are drawn per batch into lane_values_).
  std::vector<std::size_t> fields_;
  std::vector<ScenarioLanes::LaneValues> scenario_table_;
  // Whether the objective or a limit is a belt metric (the belts constraint's, set per scenario).
  bool reads_belts_ = false;
  // The designs in the lanes; a drawn batch's (or a side-by-side batch's scenario's) values of the
  // uncertain fields, lane by lane; a batch's metrics.
  DesignColumns design_columns_;
  std::vector<ScenarioLanes::LaneValues> lane_values_;
  MetricColumns columns_;
  ScenarioObserver observer_;
  AxisStatistics* axes_ = nullptr;
  const std::atomic<bool>* stop_ = nullptr;
  bool interrupted_ = false;
};

}  // namespace drivesweep
