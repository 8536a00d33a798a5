#include "drivesweep/model/wheel_sync.hpp"

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {

double rear_pulley_teeth_for_sync(const Design& d) noexcept {
  const DriveConstants c = derive_constants(d);
  return d.rear_motor_pulley_teeth * c.rear_wheel_radius_m /
         (d.gearbox_reduction * c.k_sys_front_m_per_rad);
}

double rear_wheel_diameter_for_sync_in(const Design& d) noexcept {
  const DriveConstants c = derive_constants(d);
  const double radius_m = d.gearbox_reduction * c.rear_speed_ratio * c.k_sys_front_m_per_rad;
  return 2.0 * radius_m / units::kMetresPerInch;
}

}  // namespace drivesweep
