#include "drivesweep/model/trajectory.hpp"

#include "drivesweep/model/exact_motion.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_euler.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/torque_curve.hpp"

namespace drivesweep {
namespace {

void spec_rows(const MotionConstants& c, const SimulationSettings& s, const RowSink& sink) {
  if (s.method == Method::euler) {
    (void)run_euler(c, s, 0.0, sink);
    return;
  }
  const TorqueSpeedCurve curve =
      clamped_motor_curve(c.stall_torque_nm, c.no_load_speed_rad_s, c.traction_limit_torque_nm);
  const ExactMotion motion(curve, c.inertia_eq_kg_m2, c.k_sys_m_per_rad);
  for (double t = 0.0; t <= s.total_time_s; t += s.time_step_s) {
    const double torque = curve.torque_at(motion.motor_speed_at(t));
    sink(EulerRow{t, motion.speed_at(t), motion.acceleration_at(t), torque / c.k_sys_m_per_rad,
                  torque, motion.distance_at(t),
                  torque >= c.traction_limit_torque_nm - kLimitStatusToleranceNm});
  }
}

void physical_rows(const PhysicalCurve& curve, const SimulationSettings& s, const RowSink& sink) {
  if (s.method == Method::euler) {
    (void)run_physical_euler(curve, s, 0.0, sink);
    return;
  }
  const PhysicalConstants& c = curve.constants();
  const PhysicalMotion motion(curve);
  for (double t = 0.0; t <= s.total_time_s; t += s.time_step_s) {
    const double omega = motion.motor_speed_at(t);
    const double torque = curve.applied_torque(omega);
    const PackDraw draw = curve.pack_draw(omega);
    sink(EulerRow{t, motion.speed_at(t), motion.acceleration_at(t), torque / c.k_sys_m_per_rad,
                  torque, motion.distance_at(t),
                  torque >= c.traction_limit_torque_nm - kLimitStatusToleranceNm,
                  curve.phase_current(omega), draw.pack_current_a, draw.pack_voltage_v});
  }
}

}  // namespace

void for_each_row(const Design& d, const SimulationSettings& s, const RowSink& sink) {
  if (s.model == DriveModel::physical) {
    physical_rows(PhysicalCurve(physical_constants(d, Axle::front)), s, sink);
    return;
  }
  spec_rows(motion_constants(d, derive_constants(d), Axle::front), s, sink);
}

}  // namespace drivesweep
