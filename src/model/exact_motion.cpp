#include "drivesweep/model/exact_motion.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

#include "drivesweep/model/detail/motion_phase.hpp"

namespace drivesweep {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

ExactMotion::Phase& ExactMotion::start_phase(Kind kind, double t_s, double omega,
                                             double angle) noexcept {
  Phase& p = phases_[count_++];
  motion_phase::start(p, kind, t_s, omega, angle);
  return p;
}

ExactMotion::ExactMotion(const TorqueSpeedCurve& curve, double inertia_eq_kg_m2,
                         double k_sys_m_per_rad) noexcept
    : inertia_(inertia_eq_kg_m2), k_sys_(k_sys_m_per_rad) {
  double t = 0.0;
  double omega = 0.0;
  double angle = 0.0;
  first_flat_ = curve.size() > 0 && curve[0].slope_nm_s_per_rad == 0.0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const TorqueSegment& s = curve[i];
    if (omega >= s.omega_end_rad_s) continue;
    if (!(s.torque_at(omega) > 0.0)) break;  // no torque here: the speed holds
    Phase* p = nullptr;
    if (s.slope_nm_s_per_rad == 0.0) {
      // Constant torque: constant acceleration alpha = tau / I_eq (eq. 57).
      p = &start_phase(Kind::constant_accel, t, omega, angle);
      p->alpha = s.torque_at_zero_nm / inertia_;
      p->duration_s = (s.omega_end_rad_s - omega) / p->alpha;
    } else {
      // I dw/dt = a + b w: w(tau) = w* - (w* - w0) exp(-tau / T), w* = -a/b, T = I / |b|.
      p = &start_phase(Kind::exponential, t, omega, angle);
      p->omega_target = -s.torque_at_zero_nm / s.slope_nm_s_per_rad;
      p->time_constant_s = -inertia_ / s.slope_nm_s_per_rad;
      // An end within round-off of w* (the motor line's own zero, omega_NL) is never reached.
      if (p->omega_target - s.omega_end_rad_s > kAsymptoteRoundOff * p->omega_target) {
        p->duration_s = p->time_constant_s *
                        std::log((p->omega_target - omega) / (p->omega_target - s.omega_end_rad_s));
      }
    }
    if (p->duration_s == kInf) return;
    t += p->duration_s;
    omega = s.omega_end_rad_s;
    angle = motion_phase::angle_in(*p, p->duration_s);
  }
  start_phase(Kind::hold, t, omega, angle);
}

const ExactMotion::Phase& ExactMotion::phase_at(double t_s) const noexcept {
  return motion_phase::at_time(phases_, count_, t_s);
}

double ExactMotion::motor_speed_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  return motion_phase::speed_in(p, t_s - p.t_start_s);
}

double ExactMotion::speed_at(double t_s) const noexcept { return k_sys_ * motor_speed_at(t_s); }

double ExactMotion::distance_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  return k_sys_ * motion_phase::angle_in(p, t_s - p.t_start_s);
}

double ExactMotion::acceleration_at(double t_s) const noexcept {
  const Phase& p = phase_at(t_s);
  const double tau = t_s - p.t_start_s;
  switch (p.kind) {
    case Kind::constant_accel:
      return k_sys_ * p.alpha;
    case Kind::exponential:
      return k_sys_ * (p.omega_target - motion_phase::speed_in(p, tau)) / p.time_constant_s;
    case Kind::hold:
      break;
  }
  return 0.0;
}

double ExactMotion::time_to_distance(double distance_m) const noexcept {
  if (!(distance_m > 0.0)) return 0.0;
  const double angle = distance_m / k_sys_;
  for (std::size_t i = 0; i < count_; ++i) {
    const Phase& p = phases_[i];
    const bool last = i + 1 == count_;
    if (last || angle <= phases_[i + 1].angle_start) {
      return p.t_start_s + motion_phase::time_to_angle(p, angle);
    }
  }
  return kInf;
}

double ExactMotion::flat_first_segment_time() const noexcept {
  return first_flat_ && count_ > 0 && phases_[0].kind == Kind::constant_accel
             ? phases_[0].duration_s
             : 0.0;
}

}  // namespace drivesweep
