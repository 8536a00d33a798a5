#include "drivesweep/model/physical_motion.hpp"

#include <cmath>
#include <limits>

#include "drivesweep/model/detail/motion_phase.hpp"
#include "drivesweep/model/exact_motion.hpp"

namespace drivesweep {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

PhysicalMotion::Phase& PhysicalMotion::start_phase(Kind kind, SegmentKind segment, double t_s,
                                                   double omega, double angle) noexcept {
  Phase& p = phases_[count_++];
  p = Phase{};
  motion_phase::start(p, kind, t_s, omega, angle);
  p.segment = segment;
  return p;
}

bool PhysicalMotion::set_segment_motion(const CurveSegment& s, Phase& p) const noexcept {
  const PhysicalConstants& c = curve_->constants();
  const double inertia = c.inertia_eq_kg_m2;
  switch (s.kind) {
    case SegmentKind::traction_limited:
    case SegmentKind::phase_limited: {
      // Constant net torque: constant acceleration (eq. 57).
      const double torque =
          s.kind == SegmentKind::traction_limited
              ? c.traction_limit_torque_nm - c.rolling_torque_nm
              : c.torque_per_amp_nm * (c.phase_limit_a - c.no_load_current_a) - c.rolling_torque_nm;
      if (!(torque > 0.0)) return false;
      p.kind = Kind::constant_accel;
      p.alpha = torque / inertia;
      p.duration_s = (s.omega_end_rad_s - p.omega_start) / p.alpha;
      return true;
    }
    case SegmentKind::full_duty: {
      // tau_net = n eta k_t ((V_oc - k_t w) / (R_m + M R_b) - I_n) = (n eta k_t^2 / R)(w* - w):
      // the exponential approach to w* = (V_oc - R I_n) / k_t with T = I_eq R / (n eta k_t^2).
      const double r = c.motor_resistance_ohm + c.motors_on_pack * c.battery_resistance_ohm;
      const double kt = c.torque_constant_nm_per_a;
      p.kind = Kind::exponential;
      p.omega_target = (c.open_circuit_v - r * curve_->balancing_current()) / kt;
      p.time_constant_s = inertia * r / (c.torque_per_amp_nm * kt);
      if (!(p.omega_target > p.omega_start)) return false;
      if (!s.ends_at_top_speed &&
          p.omega_target - s.omega_end_rad_s > kAsymptoteRoundOff * p.omega_target) {
        p.duration_s = p.time_constant_s * std::log((p.omega_target - p.omega_start) /
                                                    (p.omega_target - s.omega_end_rad_s));
      }
      return true;
    }
    case SegmentKind::battery_limited: {
      const double kt = c.torque_constant_nm_per_a;
      p.kind = Kind::battery_arc;
      // u = ln(tau_net) at each end, and tau_net itself (for the closed forms, not e^u again).
      const double torque_start = arc_->torque_at_emf(kt * p.omega_start);
      if (!(torque_start > 0.0)) return false;
      p.arc_start = arc_->anchor(std::log(torque_start), torque_start);
      p.arc_end_torque = s.ends_at_top_speed ? 0.0 : arc_->torque_at_emf(kt * s.omega_end_rad_s);
      if (!(p.arc_end_torque > 0.0)) {  // the arc runs on to top speed
        p.u_end = -kInf;
        p.arc_end_torque = 0.0;
        p.arc_angle_rad = kInf;
        return true;  // duration_s stays +infinity
      }
      p.u_end = std::log(p.arc_end_torque);
      const BatteryArc::Span span = arc_->span_from(p.arc_start, p.u_end, p.arc_end_torque);
      p.duration_s = span.time_s;
      p.arc_angle_rad = span.angle_rad;
      return true;
    }
  }
  return false;
}

PhysicalMotion::PhysicalMotion(const PhysicalCurve& curve) noexcept : curve_(&curve) {
  if (curve.constants().has_battery_limit) arc_.emplace(curve.constants());
  double t = 0.0;
  double omega = 0.0;
  double angle = 0.0;
  SegmentKind last = SegmentKind::traction_limited;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const CurveSegment& s = curve[i];
    Phase& p = start_phase(Kind::hold, s.kind, t, omega, angle);
    if (!set_segment_motion(s, p)) {  // no net torque here: the speed holds
      p.kind = Kind::hold;
      p.duration_s = kInf;
      return;
    }
    if (p.duration_s == kInf) return;
    t += p.duration_s;
    angle = angle_in(p, p.duration_s);
    omega = s.omega_end_rad_s;
    last = s.kind;
  }
  start_phase(Kind::hold, last, t, omega, angle);
}

const PhysicalMotion::Phase& PhysicalMotion::phase_at(double t_s) const noexcept {
  return motion_phase::at_time(phases_, count_, t_s);
}

double PhysicalMotion::arc_point_in(const Phase& p, double tau) const noexcept {
  if (tau >= p.duration_s) return p.u_end;
  return arc_->point_after_time(p.arc_start, tau, p.u_end);
}

double PhysicalMotion::omega_in(const Phase& p, double tau) const noexcept {
  if (p.kind == Kind::battery_arc) {
    return arc_->emf_at(arc_point_in(p, tau)) / curve_->constants().torque_constant_nm_per_a;
  }
  return motion_phase::speed_in(p, tau);
}

double PhysicalMotion::angle_in(const Phase& p, double tau) const noexcept {
  if (p.kind == Kind::battery_arc) {
    if (tau >= p.duration_s) return p.angle_start + p.arc_angle_rad;
    return p.angle_start + arc_->angle_from(p.arc_start, arc_point_in(p, tau));
  }
  return motion_phase::angle_in(p, tau);
}

double PhysicalMotion::net_torque_in(const Phase& p, double tau) const noexcept {
  const double inertia = curve_->constants().inertia_eq_kg_m2;
  switch (p.kind) {
    case Kind::constant_accel:
      return inertia * p.alpha;
    case Kind::exponential:
      return inertia * (p.omega_target - omega_in(p, tau)) / p.time_constant_s;
    case Kind::battery_arc:
      return std::exp(arc_point_in(p, tau));
    case Kind::hold:
      break;
  }
  return 0.0;
}

double PhysicalMotion::time_to_angle(const Phase& p, double angle, double& arc_u) const noexcept {
  if (p.kind != Kind::battery_arc) return motion_phase::time_to_angle(p, angle);
  const BatteryArc::Reached at = arc_->reach_angle(p.arc_start, angle - p.angle_start, p.u_end,
                                                   p.arc_angle_rad, p.arc_end_torque);
  arc_u = at.u;
  return at.time_s;
}

double PhysicalMotion::motor_speed_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  return omega_in(p, t_s - p.t_start_s);
}

double PhysicalMotion::speed_at(double t_s) const noexcept {
  return curve_->constants().k_sys_m_per_rad * motor_speed_at(t_s);
}

double PhysicalMotion::distance_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  return curve_->constants().k_sys_m_per_rad * angle_in(p, t_s - p.t_start_s);
}

double PhysicalMotion::acceleration_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  const PhysicalConstants& c = curve_->constants();
  return c.k_sys_m_per_rad * net_torque_in(p, t_s - p.t_start_s) / c.inertia_eq_kg_m2;
}

double PhysicalMotion::time_to_distance(double distance_m) const noexcept {
  return instant_at_distance(distance_m).t_s;
}

PhysicalMotion::Instant PhysicalMotion::instant_at_time(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  const double tau = t_s - p.t_start_s;
  return {t_s, static_cast<std::size_t>(&p - phases_.data()),
          p.kind == Kind::battery_arc ? arc_point_in(p, tau) : kNaN};
}

PhysicalMotion::Instant PhysicalMotion::instant_at_distance(double distance_m) const noexcept {
  if (!(distance_m > 0.0)) return instant_at_time(0.0);
  const double angle = distance_m / curve_->constants().k_sys_m_per_rad;
  for (std::size_t i = 0; i < count_; ++i) {
    const Phase& p = phases_[i];
    if (i + 1 == count_ || angle <= phases_[i + 1].angle_start) {
      Instant at{0.0, i, kNaN};
      at.t_s = p.t_start_s + time_to_angle(p, angle, at.arc_u);
      return at;
    }
  }
  return {kInf, count_ - 1, kNaN};  // not reached: the loop ends at the last phase (count_ >= 1)
}

double PhysicalMotion::speed_at(const Instant& at) const noexcept {
  const Phase& p = phases_[at.phase];
  const double omega = p.kind == Kind::battery_arc
                           ? arc_->emf_at(at.arc_u) / curve_->constants().torque_constant_nm_per_a
                           : omega_in(p, at.t_s - p.t_start_s);
  return curve_->constants().k_sys_m_per_rad * omega;
}

double PhysicalMotion::traction_limited_time() const noexcept {
  return count_ > 0 && phases_[0].kind == Kind::constant_accel &&
                 phases_[0].segment == SegmentKind::traction_limited
             ? phases_[0].duration_s
             : 0.0;
}

}  // namespace drivesweep
