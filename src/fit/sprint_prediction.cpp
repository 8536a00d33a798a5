#include "drivesweep/fit/sprint_prediction.hpp"

#include <algorithm>
#include <optional>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/exact_motion.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/torque_curve.hpp"
#include "drivesweep/model/trajectory.hpp"

namespace drivesweep {
namespace {

// The motion of either model's exact solution; 0 for a current.
template <class Motion>
double motion_at(const Motion& m, LoggedQuantity q, double t_s) noexcept {
  switch (q) {
    case LoggedQuantity::speed:
      return m.speed_at(t_s);
    case LoggedQuantity::distance:
      return m.distance_at(t_s);
    case LoggedQuantity::motor_speed:
      return m.motor_speed_at(t_s);
    default:
      return 0.0;
  }
}

}  // namespace

// The exact solution of one of the two models; the physical one keeps its curve alive.
struct SprintPrediction::Exact {
  std::optional<ExactMotion> spec;
  std::optional<PhysicalCurve> curve;
  std::optional<PhysicalMotion> physical;
};

SprintPrediction::SprintPrediction(const Design& d, const SimulationSettings& s, double until_s) {
  const bool physical = s.model == DriveModel::physical;
  if (physical) {
    const PhysicalConstants c = physical_constants(d, Axle::front);
    k_sys_m_per_rad_ = c.k_sys_m_per_rad;
    open_circuit_v_ = c.open_circuit_v;
  } else {
    k_sys_m_per_rad_ = derive_constants(d).k_sys_front_m_per_rad;
    open_circuit_v_ = d.battery_voltage_v;
  }
  if (s.method == Method::euler) {
    SimulationSettings loop = s;
    loop.total_time_s = until_s + s.time_step_s;
    for_each_row(d, loop, [&](const EulerRow& r) { rows_.push_back(r); });
    return;
  }
  exact_ = std::make_unique<Exact>();
  if (physical) {
    exact_->curve.emplace(physical_constants(d, Axle::front));
    exact_->physical.emplace(*exact_->curve);
  } else {
    const MotionConstants c = motion_constants(d, derive_constants(d), Axle::front);
    exact_->spec.emplace(
        clamped_motor_curve(c.stall_torque_nm, c.no_load_speed_rad_s, c.traction_limit_torque_nm),
        c.inertia_eq_kg_m2, c.k_sys_m_per_rad);
  }
}

SprintPrediction::~SprintPrediction() = default;

double SprintPrediction::at(LoggedQuantity q, double t_s) const noexcept {
  if (!(t_s > 0.0)) {  // at rest, nothing drawn
    return q == LoggedQuantity::battery_voltage ? open_circuit_v_ : 0.0;
  }
  if (!exact_) return euler_at(q, t_s);
  if (exact_->spec) return motion_at(*exact_->spec, q, t_s);  // no currents in the spec model
  const PhysicalMotion& m = *exact_->physical;
  switch (q) {
    case LoggedQuantity::battery_current:
      return exact_->curve->pack_draw(m.motor_speed_at(t_s)).pack_current_a;
    case LoggedQuantity::battery_voltage:
      return exact_->curve->pack_draw(m.motor_speed_at(t_s)).pack_voltage_v;
    case LoggedQuantity::phase_current:
      return exact_->curve->phase_current(m.motor_speed_at(t_s));
    default:
      return motion_at(m, q, t_s);
  }
}

double SprintPrediction::euler_at(LoggedQuantity q, double t_s) const noexcept {
  // The last row at or before t (rows_ holds t_n up to past the last sample).
  const auto after = std::upper_bound(rows_.begin(), rows_.end(), t_s,
                                      [](double t, const EulerRow& r) { return t < r.time_s; });
  const EulerRow& r = after == rows_.begin() ? rows_.front() : *(after - 1);
  const double tau = t_s - r.time_s;
  const double speed = r.speed_m_per_s + r.accel_m_per_s2 * tau;
  switch (q) {
    case LoggedQuantity::speed:
      return speed;
    case LoggedQuantity::distance:
      return r.distance_m + r.speed_m_per_s * tau + 0.5 * r.accel_m_per_s2 * tau * tau;
    case LoggedQuantity::motor_speed:
      return speed / k_sys_m_per_rad_;
    case LoggedQuantity::battery_current:
      return r.pack_current_a;
    case LoggedQuantity::battery_voltage:
      return r.pack_voltage_v;
    case LoggedQuantity::phase_current:
      return r.phase_current_a;
  }
  return 0.0;
}

double SprintPrediction::traction_limited_time_s() const noexcept {
  if (exact_) {
    return exact_->spec ? exact_->spec->flat_first_segment_time()
                        : exact_->physical->traction_limited_time();
  }
  double limited = 0.0;
  for (const EulerRow& r : rows_) {
    if (!r.traction_limited) break;
    limited = r.time_s;
  }
  return limited;
}

}  // namespace drivesweep
