#pragma once
// The exact solution of I_eq d(omega)/dt = tau(omega) from rest (spec eqs. 46, 57-59) for a
// piecewise-linear torque-speed curve: each flat segment is constant acceleration, each falling
// one an exponential approach to the speed where its line reaches zero torque. No time step.

#include <array>
#include <cstddef>

#include "drivesweep/model/torque_curve.hpp"

namespace drivesweep {

// A few ulps: how close to its asymptote (w* = -a/b) a falling segment's end may be and still
// count as the asymptote, never reached.
inline constexpr double kAsymptoteRoundOff = 0x1p-50;

class ExactMotion {
 public:
  // inertia_eq_kg_m2 > 0 and k_sys_m_per_rad > 0 are preconditions.
  ExactMotion(const TorqueSpeedCurve& curve, double inertia_eq_kg_m2,
              double k_sys_m_per_rad) noexcept;

  [[nodiscard]] double motor_speed_at(double t_s) const noexcept;   // rad/s
  [[nodiscard]] double speed_at(double t_s) const noexcept;         // m/s
  [[nodiscard]] double distance_at(double t_s) const noexcept;      // m
  [[nodiscard]] double acceleration_at(double t_s) const noexcept;  // m/s^2
  // Time to cover distance_m from rest, to full double precision; +infinity if never reached.
  [[nodiscard]] double time_to_distance(double distance_m) const noexcept;
  // Time spent in the curve's first segment when that segment is flat (the traction-limited
  // phase of the clamped motor curve); 0 when the first segment is not flat.
  [[nodiscard]] double flat_first_segment_time() const noexcept;

 private:
  // One phase of motion: constant acceleration (rate = alpha), exponential approach
  // (target speed and time constant), or holding a constant speed.
  enum class Kind { constant_accel, exponential, hold };
  struct Phase {  // no member initialisers: phases_ beyond count_ are never touched
    Kind kind;
    double t_start_s;
    double duration_s;       // +infinity for the last phase
    double omega_start;      // rad/s
    double angle_start;      // rad of motor rotation at t_start
    double alpha;            // rad/s^2, constant_accel
    double omega_target;     // rad/s, exponential
    double time_constant_s;  // exponential
  };

  [[nodiscard]] const Phase& phase_at(double t_s) const noexcept;
  // Appends a phase with the given start, lasting forever until its caller says otherwise.
  Phase& start_phase(Kind kind, double t_s, double omega, double angle) noexcept;

  // Only the first count_ are set: no time spent clearing the rest (this is the sweep's hot path).
  std::array<Phase, TorqueSpeedCurve::kMaxSegments + 1> phases_;
  std::size_t count_ = 0;
  double inertia_ = 0;
  double k_sys_ = 0;
  bool first_flat_ = false;
};

}  // namespace drivesweep
