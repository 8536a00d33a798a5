#pragma once
// The exact solution of I_eq d(omega)/dt = tau_net(omega) from rest on the physical curve
// (docs/physical-model.md, "What stays true"): one phase per segment of the curve, each in closed
// form. A flat segment (traction- or phase-limited) is constant acceleration (eq. 57), a
// full-duty one the exponential approach to the speed where its line's net torque is 0
// (eqs. 58-59), a battery-limited one the arc of battery_arc.hpp. No time step.

#include <array>
#include <cstddef>
#include <optional>

#include "drivesweep/model/battery_arc.hpp"
#include "drivesweep/model/physical_curve.hpp"

namespace drivesweep {

class PhysicalMotion {
 public:
  enum class Kind { constant_accel, exponential, battery_arc, hold };
  struct Phase {
    Kind kind;
    SegmentKind segment;  // the curve's segment (hold: the last one's, or none moved)
    double t_start_s;
    double duration_s;       // +infinity for the last phase
    double omega_start;      // rad/s
    double angle_start;      // rad of motor rotation at t_start
    double alpha;            // rad/s^2, constant_accel
    double omega_target;     // rad/s, exponential: where the line's net torque is 0
    double time_constant_s;  // exponential
    // battery_arc: its start u = ln(tau_net) anchored, its end u (-infinity at top speed) and
    // tau_net there (e^u_end, 0 at top speed), and the angle it turns in all (+infinity to top
    // speed).
    BatteryArc::Anchor arc_start;
    double u_end;
    double arc_end_torque;
    double arc_angle_rad;
  };

  // A moment of the motion: its time, its phase, and on a battery arc its point u (NaN on other
  // phases), solved once and shared by whatever is evaluated there.
  struct Instant {
    double t_s;
    std::size_t phase;
    double arc_u;
  };

  // Refers to `curve`: keep it alive.
  explicit PhysicalMotion(const PhysicalCurve& curve) noexcept;
  explicit PhysicalMotion(PhysicalCurve&&) = delete;

  [[nodiscard]] double motor_speed_at(double t_s) const noexcept;   // rad/s
  [[nodiscard]] double speed_at(double t_s) const noexcept;         // m/s
  [[nodiscard]] double distance_at(double t_s) const noexcept;      // m
  [[nodiscard]] double acceleration_at(double t_s) const noexcept;  // m/s^2
  // Time to cover distance_m from rest, to full double precision; +infinity if never reached.
  [[nodiscard]] double time_to_distance(double distance_m) const noexcept;
  // The instant at time t_s >= 0, and the instant the motion has covered distance_m (its t_s as
  // time_to_distance gives it; its arc_u the point the distance solve finds).
  [[nodiscard]] Instant instant_at_time(double t_s) const noexcept;
  [[nodiscard]] Instant instant_at_distance(double distance_m) const noexcept;
  [[nodiscard]] double speed_at(const Instant& at) const noexcept;  // m/s
  // The duration of the traction-limited phase from rest; 0 when there is none.
  [[nodiscard]] double traction_limited_time() const noexcept;

  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] const Phase& operator[](std::size_t i) const noexcept { return phases_[i]; }
  [[nodiscard]] const Phase& phase_at(double t_s) const noexcept;
  [[nodiscard]] const PhysicalCurve& curve() const noexcept { return *curve_; }
  // The battery-limited arc's closed forms (set when the curve has a battery limit).
  [[nodiscard]] const std::optional<BatteryArc>& arc() const noexcept { return arc_; }

  // Within phase p, tau after its start (0 <= tau <= its duration): the motor speed, the angle
  // turned since rest, the net torque, and on a battery arc its point u.
  [[nodiscard]] double omega_in(const Phase& p, double tau) const noexcept;
  [[nodiscard]] double angle_in(const Phase& p, double tau) const noexcept;
  [[nodiscard]] double net_torque_in(const Phase& p, double tau) const noexcept;
  [[nodiscard]] double arc_point_in(const Phase& p, double tau) const noexcept;

 private:
  // The time from p's start to the angle turned since rest, and on a battery arc the point there.
  [[nodiscard]] double time_to_angle(const Phase& p, double angle, double& arc_u) const noexcept;
  Phase& start_phase(Kind kind, SegmentKind segment, double t_s, double omega,
                     double angle) noexcept;
  // Sets p's motion on segment s and its duration; false when the segment has no net torque at
  // its start (then the speed holds).
  bool set_segment_motion(const CurveSegment& s, Phase& p) const noexcept;

  const PhysicalCurve* curve_;
  std::optional<BatteryArc> arc_;
  // Phases [0, count_) are set (start_phase); the rest are never read, so never initialised.
  std::array<Phase, PhysicalCurve::kMaxSegments + 1> phases_;
  std::size_t count_ = 0;
};

}  // namespace drivesweep
