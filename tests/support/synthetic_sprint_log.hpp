#pragma once
// Synthetic logged sprints for the fit's tests: a design's exact motion (the spec model's or the
// physical model's) sampled at irregular times with Gaussian noise, after a stretch at rest.

#include <string>
#include <vector>

#include "drivesweep/fit/fit_log.hpp"
#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/model/design.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep::test {

struct Truth {
  Design design;
  SimulationSettings settings;
};

// The logged columns of a synthetic log, each with its noise's standard deviation.
struct Logged {
  LoggedQuantity quantity;
  std::string column;
  double sd;
};

// A log of `truth` from t = 0 (rest) to t_end in the log's clock, the throttle opening at
// `start_s`, sampled at irregular intervals around 1 / rate_hz, each column with its own noise.
[[nodiscard]] FitLog synthetic_log(const Truth& truth, double start_s, double t_end, double rate_hz,
                                   const std::vector<Logged>& columns, unsigned seed);

// Each named parameter free within its hard bounds.
[[nodiscard]] std::vector<FreeParameter> free_parameters(const std::vector<std::string>& names);

}  // namespace drivesweep::test
