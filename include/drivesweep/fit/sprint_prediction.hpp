#pragma once
// What a design's model says a logged quantity is at time t after the throttle opens, from rest:
// the exact solution's closed forms at t (exact_motion.hpp, physical_motion.hpp), or the Euler
// loop's motion at t (constant acceleration a_n within each step, as its distance integral has
// it; the currents of the step's row). Before t = 0 the robot is at rest and draws nothing.

#include <memory>
#include <vector>

#include "drivesweep/fit/fit_log.hpp"
#include "drivesweep/model/design.hpp"
#include "drivesweep/model/euler_motion.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

class SprintPrediction {
 public:
  // The Euler loop runs to until_s (>= 0); the exact solution has no end.
  SprintPrediction(const Design& d, const SimulationSettings& s, double until_s);
  ~SprintPrediction();
  SprintPrediction(const SprintPrediction&) = delete;
  SprintPrediction& operator=(const SprintPrediction&) = delete;

  // In SI units (fit_log.hpp, LoggedQuantity).
  [[nodiscard]] double at(LoggedQuantity q, double t_s) const noexcept;
  // The time the robot is traction-limited from rest (0 when it never is).
  [[nodiscard]] double traction_limited_time_s() const noexcept;

 private:
  struct Exact;
  [[nodiscard]] double euler_at(LoggedQuantity q, double t_s) const noexcept;

  double k_sys_m_per_rad_ = 0;
  double open_circuit_v_ = 0;
  std::unique_ptr<Exact> exact_;  // null with Method::euler
  std::vector<EulerRow> rows_;    // Method::euler
};

}  // namespace drivesweep
