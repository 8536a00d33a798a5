#pragma once
// The motion of one design as rows at the Euler loop's times t_n (spec Section 12), from either
// method: the Euler loop itself, or the exact solution sampled at the same times.

#include <functional>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/euler_motion.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

using RowSink = std::function<void(const EulerRow&)>;

// Rows for t_n = 0, dt, 2 dt, ... while t_n <= t_end (t accumulated as the calculator does), of
// the design's motion with the front axle's K_sys in s.model's drive model; the physical model's
// rows carry its currents. With Method::exact the status uses the calculator's rule on the exact
// torque.
void for_each_row(const Design& d, const SimulationSettings& s, const RowSink& sink);

}  // namespace drivesweep
