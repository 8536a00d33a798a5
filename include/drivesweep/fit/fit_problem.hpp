#pragma once
// The least-squares problem of `drivesweep fit`: the residuals between the logged values and the
// model's prediction (sprint_prediction.hpp) at the sample times, over a vector x of the free
// parameters followed by one time offset per log (when that log's throttle opened, in the log's
// clock). Each channel's residuals are divided by its weight (its noise level, or its scale).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "drivesweep/fit/fit_log.hpp"
#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

struct FreeParameter {
  const ParameterInfo* info = nullptr;
  ValueRange bounds;  // within the parameter's rule
};

// One logged value the fit uses.
struct FitSample {
  std::size_t log = 0;
  std::size_t channel = 0;  // in FitLog::channels
  double time_s = 0;        // the log's clock
  double value = 0;         // in the logged unit
};

class FitProblem {
 public:
  // Reads every non-empty cell of the logs at times <= until_s (all when not given).
  FitProblem(const Design& base, const SimulationSettings& settings,
             std::vector<FreeParameter> free, std::vector<FitLog> logs,
             std::optional<double> until_s);

  [[nodiscard]] std::size_t parameter_count() const noexcept { return free_.size() + logs_.size(); }
  [[nodiscard]] std::size_t residual_count() const noexcept { return samples_.size(); }
  [[nodiscard]] const Design& base() const noexcept { return base_; }
  [[nodiscard]] const std::vector<FreeParameter>& free() const noexcept { return free_; }
  [[nodiscard]] const std::vector<FitLog>& logs() const noexcept { return logs_; }
  [[nodiscard]] const std::vector<FitSample>& samples() const noexcept { return samples_; }
  [[nodiscard]] const SimulationSettings& settings() const noexcept { return settings_; }
  // The bounds of x: the free parameters', then each offset's (from a second before the log's
  // first sample to its last).
  [[nodiscard]] std::vector<double> lower() const;
  [[nodiscard]] std::vector<double> upper() const;
  // The names of x's entries: parameter names, then "time_offset_s[i]".
  [[nodiscard]] std::string name(std::size_t i) const;

  [[nodiscard]] Design design_at(std::span<const double> x) const;
  // This problem with the free parameters `held` (indices in x) held at the base design's
  // values: they leave x, the rest keep their order; the samples and weights are this one's.
  [[nodiscard]] FitProblem holding(std::span<const std::size_t> held) const;
  // Each sample's prediction in its logged unit; false when x's design breaks a rule between
  // parameters (a battery limit that leaves the pack no voltage), out untouched then.
  [[nodiscard]] bool predict(std::span<const double> x, std::vector<double>& out) const;
  // (value - prediction) / weight of the sample's channel; false as predict.
  [[nodiscard]] bool residuals(std::span<const double> x, std::vector<double>& out) const;

  // The weight of log l's channel c: set by the caller (the driver), 1 at first.
  void set_weight(std::size_t l, std::size_t c, double w) { weights_[l][c] = w; }
  [[nodiscard]] double weight(std::size_t l, std::size_t c) const { return weights_[l][c]; }
  // A guess of log l's offset from the data: shortly before its motion first rises.
  [[nodiscard]] double offset_guess(std::size_t l) const;

 private:
  Design base_;
  SimulationSettings settings_;
  std::vector<FreeParameter> free_;
  std::vector<FitLog> logs_;
  std::vector<FitSample> samples_;
  std::vector<std::vector<double>> weights_;
};

}  // namespace drivesweep
