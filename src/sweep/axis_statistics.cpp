#include "drivesweep/sweep/axis_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "drivesweep/sweep/robust_judge.hpp"

namespace drivesweep {

AxisStatistics::AxisStatistics(const Study& study)
    : axes_(study.report.pareto),
      statistic_(study.objective->statistic.value_or(RobustStatistic{})),
      objective_(study.objective->metric),
      worst_(axes_.size()),
      sum_(axes_.size()),
      values_(statistic_.kind == RobustStatistic::Kind::percentile ? axes_.size() : 0) {}

void AxisStatistics::start() {
  count_ = 0;
  std::ranges::fill(worst_, -std::numeric_limits<double>::infinity());
  std::ranges::fill(sum_, 0.0);
  for (std::vector<double>& v : values_) v.clear();
}

void AxisStatistics::add(const Metrics& m) {
  ++count_;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const double v = m[axes_[i].metric];
    const double key = !std::isfinite(v)   ? std::numeric_limits<double>::infinity()
                       : axes_[i].maximize ? -v
                                           : v;
    worst_[i] = std::max(worst_[i], key);
    sum_[i] += key;
    if (!values_.empty()) values_[i].push_back(key);
  }
}

Metrics AxisStatistics::values(double objective_statistic) {
  Metrics out;
  out.values.fill(std::numeric_limits<double>::quiet_NaN());
  out[objective_] = objective_statistic;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    double key = worst_[i];
    if (statistic_.kind == RobustStatistic::Kind::mean) {
      key = sum_[i] / static_cast<double>(count_);
    } else if (statistic_.kind == RobustStatistic::Kind::percentile) {
      key = nearest_rank_percentile(values_[i], statistic_.percentile);
    }
    out[axes_[i].metric] = axes_[i].maximize ? -key : key;
  }
  return out;
}

}  // namespace drivesweep
