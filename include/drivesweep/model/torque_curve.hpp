#pragma once
// A piecewise-linear torque-speed curve tau(omega) = a_i + b_i omega on consecutive motor-speed
// segments. The spec's clamped motor line (eqs. 74-75) is one such curve; later motor models
// (a flat current-limited region, battery sag) are too. Fixed capacity: no heap.

#include <array>
#include <cstddef>

namespace drivesweep {

struct TorqueSegment {
  double omega_start_rad_s;  // segment covers [omega_start, omega_end)
  double omega_end_rad_s;
  double torque_at_zero_nm;   // a: the line's value extrapolated to omega = 0
  double slope_nm_s_per_rad;  // b <= 0: torque falls (or stays flat) with speed

  [[nodiscard]] constexpr double torque_at(double omega) const noexcept {
    return torque_at_zero_nm + slope_nm_s_per_rad * omega;
  }
};

// Segments start at omega = 0 and are contiguous; beyond the last one the torque is 0.
class TorqueSpeedCurve {
 public:
  static constexpr std::size_t kMaxSegments = 6;

  // Appends [previous end, omega_end) with the line a + b omega. Preconditions: b <= 0,
  // omega_end greater than the previous end, fewer than kMaxSegments segments so far.
  void append(double omega_end_rad_s, double torque_at_zero_nm, double slope_nm_s_per_rad) noexcept;

  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] const TorqueSegment& operator[](std::size_t i) const noexcept { return seg_[i]; }
  [[nodiscard]] double torque_at(double omega_rad_s) const noexcept;

 private:
  std::array<TorqueSegment, kMaxSegments> seg_;  // only the first count_ are set
  std::size_t count_ = 0;
};

// The spec's applied torque, min(max(tau_0 (1 - omega/omega_NL), 0), tau_limit) (eqs. 74-75):
// flat at tau_limit up to the speed where the motor line meets it, then the falling line to
// omega_NL. Empty (no torque at all) when tau_0 <= 0 or tau_limit <= 0.
[[nodiscard]] TorqueSpeedCurve clamped_motor_curve(double stall_torque_nm,
                                                   double no_load_speed_rad_s,
                                                   double traction_limit_torque_nm) noexcept;

}  // namespace drivesweep
