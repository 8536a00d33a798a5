#include "drivesweep/fit/fit_problem.hpp"

#include <algorithm>
#include <cmath>

#include "drivesweep/fit/sprint_prediction.hpp"
#include "drivesweep/model/validation.hpp"

namespace drivesweep {
namespace {

// How far before a log's first sample its throttle may have opened.
constexpr double kOffsetBeforeFirstSampleS = 1.0;
// The motion's rise that marks the start, as a share of its largest logged value.
constexpr double kStartRiseShare = 0.02;

}  // namespace

FitProblem::FitProblem(const Design& base, const SimulationSettings& settings,
                       std::vector<FreeParameter> free, std::vector<FitLog> logs,
                       std::optional<double> until_s)
    : base_(base), settings_(settings), free_(std::move(free)), logs_(std::move(logs)) {
  for (std::size_t l = 0; l < logs_.size(); ++l) {
    const FitLog& log = logs_[l];
    weights_.emplace_back(log.channels.size(), 1.0);
    for (std::size_t i = 0; i < log.time_s.size(); ++i) {
      if (until_s && log.time_s[i] > *until_s) break;
      for (std::size_t c = 0; c < log.channels.size(); ++c) {
        const double y = log.channels[c].values[i];
        if (!std::isnan(y)) samples_.push_back({l, c, log.time_s[i], y});
      }
    }
  }
}

std::vector<double> FitProblem::lower() const {
  std::vector<double> out;
  for (const FreeParameter& f : free_) out.push_back(f.bounds.min);
  for (const FitLog& log : logs_) out.push_back(log.time_s.front() - kOffsetBeforeFirstSampleS);
  return out;
}

std::vector<double> FitProblem::upper() const {
  std::vector<double> out;
  for (const FreeParameter& f : free_) out.push_back(f.bounds.max);
  for (const FitLog& log : logs_) out.push_back(log.time_s.back());
  return out;
}

std::string FitProblem::name(std::size_t i) const {
  if (i < free_.size()) return std::string(free_[i].info->name);
  return "time_offset_s[" + std::to_string(i - free_.size()) + "]";
}

Design FitProblem::design_at(std::span<const double> x) const {
  Design d = base_;
  for (std::size_t i = 0; i < free_.size(); ++i) d.*(free_[i].info->member) = x[i];
  return d;
}

FitProblem FitProblem::holding(std::span<const std::size_t> held) const {
  FitProblem out = *this;
  out.free_.clear();
  for (std::size_t i = 0; i < free_.size(); ++i) {
    if (std::find(held.begin(), held.end(), i) == held.end()) out.free_.push_back(free_[i]);
  }
  return out;
}

bool FitProblem::predict(std::span<const double> x, std::vector<double>& out) const {
  const Design d = design_at(x);
  if (!validate(d, settings_.model).empty()) return false;
  double until = 0.0;
  for (std::size_t l = 0; l < logs_.size(); ++l) {
    until = std::max(until, logs_[l].time_s.back() - x[free_.size() + l]);
  }
  const SprintPrediction model(d, settings_, until);
  out.resize(samples_.size());
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const FitSample& s = samples_[i];
    const LogChannel& ch = logs_[s.log].channels[s.channel];
    out[i] = model.at(ch.quantity, s.time_s - x[free_.size() + s.log]) / ch.si_per_unit;
  }
  return true;
}

bool FitProblem::residuals(std::span<const double> x, std::vector<double>& out) const {
  if (!predict(x, out)) return false;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const FitSample& s = samples_[i];
    out[i] = (s.value - out[i]) / weights_[s.log][s.channel];
  }
  return true;
}

double FitProblem::offset_guess(std::size_t l) const {
  const FitLog& log = logs_[l];
  const std::vector<double>& v = log.motion().values;
  double largest = 0.0;
  for (double y : v) {
    if (!std::isnan(y)) largest = std::max(largest, std::fabs(y));
  }
  // The sample before the first that rises past the threshold.
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isnan(v[i]) && std::fabs(v[i]) > kStartRiseShare * largest) {
      return i == 0 ? log.time_s.front() : log.time_s[i - 1];
    }
  }
  return log.time_s.front();
}

}  // namespace drivesweep
