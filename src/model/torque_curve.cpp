#include "drivesweep/model/torque_curve.hpp"

#include <algorithm>
#include <cassert>

namespace drivesweep {

void TorqueSpeedCurve::append(double omega_end_rad_s, double torque_at_zero_nm,
                              double slope_nm_s_per_rad) noexcept {
  assert(count_ < kMaxSegments);
  assert(slope_nm_s_per_rad <= 0.0);
  const double start = count_ == 0 ? 0.0 : seg_[count_ - 1].omega_end_rad_s;
  assert(omega_end_rad_s > start);
  seg_[count_++] = {start, omega_end_rad_s, torque_at_zero_nm, slope_nm_s_per_rad};
}

double TorqueSpeedCurve::torque_at(double omega_rad_s) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    if (omega_rad_s < seg_[i].omega_end_rad_s) return seg_[i].torque_at(omega_rad_s);
  }
  return 0.0;
}

TorqueSpeedCurve clamped_motor_curve(double stall_torque_nm, double no_load_speed_rad_s,
                                     double traction_limit_torque_nm) noexcept {
  TorqueSpeedCurve curve;
  if (!(stall_torque_nm > 0.0) || !(traction_limit_torque_nm > 0.0) ||
      !(no_load_speed_rad_s > 0.0)) {
    return curve;
  }
  const double slope = -stall_torque_nm / no_load_speed_rad_s;  // eq. (35)
  if (stall_torque_nm > traction_limit_torque_nm) {
    // The motor line meets the cap where tau_0 (1 - omega/omega_NL) = tau_limit.
    const double omega_knee =
        no_load_speed_rad_s * (1.0 - traction_limit_torque_nm / stall_torque_nm);
    if (omega_knee > 0.0) curve.append(omega_knee, traction_limit_torque_nm, 0.0);
  }
  curve.append(no_load_speed_rad_s, stall_torque_nm, slope);
  return curve;
}

}  // namespace drivesweep
