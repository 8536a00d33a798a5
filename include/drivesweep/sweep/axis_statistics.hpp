#pragma once
// An uncertain study's values on its Pareto axes: each axis's metric across a design's scenarios,
// streamed scenario by scenario (RobustJudge calls add), reduced by the objective's statistic
// taken the unfavourable way for the axis's direction. In "smaller is better" form (a maximised
// metric negated): "worst" is the largest value, "mean" the mean, "pNN" the value of nearest rank
// ceil(NN / 100 * S) of the S values sorted from best to worst; the result is turned back (a
// maximised axis's worst is its smallest value). A value that is not finite (not reached) counts
// as the worst value there is. Memory: one value per scenario and axis when a percentile needs
// them, reused from design to design.

#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/report_options.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

class AxisStatistics {
 public:
  // Precondition: the study has an uncertainty block and an objective with its statistic set.
  explicit AxisStatistics(const Study& study);

  // Forgets the last design's values.
  void start();
  // One scenario's metrics, in scenario order.
  void add(const Metrics& m);
  // The statistic of each axis over the scenarios added since start() (at least one), and the
  // ranking's statistic of the objective: `objective_statistic` on the objective's metric
  // (unless it is an axis), NaN on every other metric.
  [[nodiscard]] Metrics values(double objective_statistic);

 private:
  std::vector<ParetoMetric> axes_;
  RobustStatistic statistic_;
  Metric objective_;
  std::size_t count_ = 0;
  std::vector<double> worst_, sum_;          // per axis, smaller is better
  std::vector<std::vector<double>> values_;  // per axis, when a percentile needs them
};

}  // namespace drivesweep
