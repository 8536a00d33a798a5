// The push and pivot-turn metrics of a physical design (docs/match-model.md, "Metrics").
#include <algorithm>
#include <cmath>
#include <limits>

#include "bracketed_root.hpp"
#include "drivesweep/model/match.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/pivot_turn.hpp"
#include "drivesweep/model/thermal_network.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kResistanceReferenceC = 25.0;
constexpr double kDegreesPerRadian = 180.0 / units::kPi;

// Pushing from T_a under the constant loss P, the time the winding's rise w(t) takes to reach
// `rise` (below the steady state): w rises monotonically (both modes' steady parts are >= 0 and
// decay), so a bracket is grown from the slow mode's time constant and the crossing solved.
double time_to_rise(const ThermalNetwork& net, double loss_w, double rise) noexcept {
  const ExponentialLoss loss = ExponentialLoss::constant(loss_w);
  const ThermalNetwork::State rest{};
  const auto over = [&](double t) { return net.winding_rise(net.after(rest, loss, t)) - rise; };
  double hi = -1.0 / net.rate(1);
  double f_hi = over(hi);
  double lo = 0.0;
  double f_lo = -rise;
  for (int i = 0; i < 2100 && f_hi < 0.0; ++i) {
    lo = hi;
    f_lo = f_hi;
    hi *= 2.0;
    f_hi = over(hi);
  }
  if (f_hi == 0.0) return hi;
  if (f_hi < 0.0) return kInf;
  return match_detail::bracketed_root(over, lo, hi, f_lo, f_hi);
}

// At R(T_max), the hottest the winding gets before the limit: NaN when the steady state does not
// exceed it.
double push_time_to_limit(const Design& d, const DriveConstants& dc) noexcept {
  if (!d.has_thermal_network() || !d.has_winding_limit()) return kNaN;
  Design hot = d;
  hot.motor_resistance_ohm =
      d.motor_resistance_ohm *
      (1.0 + d.motor_resistance_temperature_coefficient_per_k *
                 (d.motor_max_winding_temperature_c - kResistanceReferenceC));
  const PhysicalCurve curve(physical_constants(hot, dc, Axle::front));
  const double current = curve.phase_current(0.0);
  const double loss = current * current * hot.motor_resistance_ohm;
  const double rise = d.motor_max_winding_temperature_c - d.ambient_temperature_c;
  const double steady = loss * (d.motor_winding_to_case_k_per_w + d.motor_case_to_ambient_k_per_w);
  if (!(steady > rise)) return kNaN;
  const ThermalNetwork net(d.motor_winding_to_case_k_per_w, d.motor_case_to_ambient_k_per_w,
                           d.motor_heat_capacity_j_per_k, d.motor_case_heat_capacity_j_per_k);
  return time_to_rise(net, loss, rise);
}

void turn_metrics(const Design& d, const SimulationSettings& s, const DriveConstants& dc,
                  const PhysicalCurve& straight, PushTurnMetrics& out) noexcept {
  const PhysicalConstants& c = straight.constants();
  const PivotGeometry g = pivot_geometry(d);
  const double resisting = pivot_scrub_torque(c, g) + c.rolling_torque_nm;
  out.turn_force_ratio = std::min(straight.stall_torque(), c.traction_limit_torque_nm) / resisting;
  const PhysicalCurve turn(pivot_constants(d, dc, c, g));
  const double yaw_per_motor_rad = c.k_sys_m_per_rad * g.turn_rate_per_surface_m;
  out.pivot_turn_rate_deg_per_s = turn.top_speed_rad_s() * yaw_per_motor_rad * kDegreesPerRadian;
  out.pivot_180_time_s = kInf;
  if (!turn.moves()) return;
  const PhysicalMotion motion(turn);
  const double time = motion.time_to_distance(units::kPi / g.turn_rate_per_surface_m);
  if (time <= s.total_time_s) out.pivot_180_time_s = time;
}

}  // namespace

PushTurnMetrics compute_push_turn_metrics(const Design& d,
                                          const SimulationSettings& settings) noexcept {
  const DriveConstants dc = derive_constants(d);
  const PhysicalCurve curve(physical_constants(d, dc, Axle::front));
  PushTurnMetrics out{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  out.push_phase_current_a = curve.phase_current(0.0);
  out.push_battery_current_a = curve.pack_draw(0.0).pack_current_a;
  out.push_time_to_winding_limit_s = push_time_to_limit(d, dc);
  if (d.has_footprint()) turn_metrics(d, settings, dc, curve, out);
  return out;
}

}  // namespace drivesweep
