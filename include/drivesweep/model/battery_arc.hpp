#pragma once
// The exact motion on a battery-limited segment of the physical curve
// (docs/physical-model.md, "Equations"): there
// each ESC draws the power P = (V_oc - M R_b B) B, so the phase current is
// I_3 = (sqrt(E^2 + q) - E) / (2 R_m) with q = 4 R_m P, and the torque is not straight in omega.
// Euler's substitution s = sqrt(E^2 + q) - E (so I_3 = s / (2 R_m), E = (q - s^2) / (2 s),
// dE = -(q + s^2) / (2 s^2) ds; s falls from sqrt(q) at rest) makes the net torque
// tau_net = A s - C, A = n eta k_t / (2 R_m), C = n eta k_t I_0 + tau_rr, and every integral of
// I_eq d(omega)/dt = tau_net rational in s:
//   t     = I_eq / (2 k_t)   int (q + s^2) / (s^2 (A s - C)) ds
//   angle = I_eq / (4 k_t^2) int (q^2 - s^4) / (s^3 (A s - C)) ds
//   heat  = I_eq / (8 R_m k_t) int (q + s^2) / (A s - C) ds          (int I_p^2 R_m dt)
// each over s from the later point up to the earlier. Their antiderivatives are closed forms in
// ln(A s - C) and powers of s (battery_arc.cpp). A point of the arc is named by
// u = ln(tau_net) = ln(A s - C): the motion falls towards the top speed as u falls to -infinity,
// and the logarithms that diverge there are differences of u, exact however close it gets.

#include "drivesweep/model/physical_curve.hpp"

namespace drivesweep {

class BatteryArc {
 public:
  // Preconditions: a battery limit, R_m > 0, P > 0.
  explicit BatteryArc(const PhysicalConstants& c) noexcept;

  // tau_net = A s - C at back-EMF E, and u = its logarithm (-infinity where tau_net <= 0).
  [[nodiscard]] double torque_at_emf(double emf_v) const noexcept;
  [[nodiscard]] double log_torque_at_emf(double emf_v) const noexcept;
  [[nodiscard]] double s_at(double u) const noexcept;  // (C + e^u) / A, V
  // s where tau_net = torque (= e^u): s_at's value from a known e^u.
  [[nodiscard]] double s_at_torque(double torque) const noexcept { return (c_ + torque) / a_; }
  [[nodiscard]] double emf_at(double u) const noexcept;      // (q - s^2) / (2 s), V
  [[nodiscard]] double current_at(double u) const noexcept;  // I_3 = s / (2 R_m), A

  // The antiderivatives' terms at a start point u (phi / s^2, psi / s^3, e^u), which every span
  // from it needs: computed once per start (the same operations, so the same bits, as each
  // by-u call below makes).
  struct Anchor {
    double u;
    double time_term;   // phi / s^2
    double angle_term;  // psi / s^3
    double torque;      // e^u
  };
  struct Span {
    double time_s, angle_rad;
  };
  [[nodiscard]] Anchor anchor(double u_from) const noexcept;
  // The same where e^u_from is known (torque_from).
  [[nodiscard]] Anchor anchor(double u_from, double torque_from) const noexcept;

  // From point u_from to the later point u_to <= u_from (u_to may be -infinity): the time (s),
  // the motor's angle turned (rad), and the heat in one motor's windings (J).
  [[nodiscard]] double time_between(double u_from, double u_to) const noexcept;
  [[nodiscard]] double angle_between(double u_from, double u_to) const noexcept;
  [[nodiscard]] double heat_between(double u_from, double u_to) const noexcept;
  // The same from an anchored u_from; span_from gives the time and the angle from one point.
  [[nodiscard]] double time_from(const Anchor& from, double u_to) const noexcept;
  [[nodiscard]] double angle_from(const Anchor& from, double u_to) const noexcept;
  [[nodiscard]] double heat_from(const Anchor& from, double u_to) const noexcept;
  [[nodiscard]] Span span_from(const Anchor& from, double u_to) const noexcept;
  // The same where e^u_to is known (torque_to; u_to finite).
  [[nodiscard]] double time_from(const Anchor& from, double u_to, double torque_to) const noexcept;
  [[nodiscard]] double heat_from(const Anchor& from, double u_to, double torque_to) const noexcept;
  [[nodiscard]] Span span_from(const Anchor& from, double u_to, double torque_to) const noexcept;

  // The later point reached after time tau_s, or after turning angle_rad, from u_from; never
  // below u_floor (the segment's end), to full double precision.
  [[nodiscard]] double point_after_time(double u_from, double tau_s, double u_floor) const noexcept;
  [[nodiscard]] double point_after_angle(double u_from, double angle_rad,
                                         double u_floor) const noexcept;
  [[nodiscard]] double point_after_time(const Anchor& from, double tau_s,
                                        double u_floor) const noexcept;
  // floor_angle_rad: the angle from u_from to u_floor where known (else infinity), and
  // floor_torque = e^u_floor, for a first guess.
  [[nodiscard]] double point_after_angle(const Anchor& from, double angle_rad, double u_floor,
                                         double floor_angle_rad,
                                         double floor_torque) const noexcept;
  // The same point and the time from u_from to it (time_from's, to round-off).
  struct Reached {
    double u, time_s;
  };
  [[nodiscard]] Reached reach_angle(const Anchor& from, double angle_rad, double u_floor,
                                    double floor_angle_rad, double floor_torque) const noexcept;

 private:
  struct Point;
  [[nodiscard]] Point point(double u) const noexcept;
  [[nodiscard]] Point point(double u, double torque) const noexcept;  // torque = e^u, known
  // d/du and d^2/du^2 of the time and of the angle at point b.
  struct Slopes {
    double first, second;
  };
  [[nodiscard]] Slopes time_slopes(const Point& b) const noexcept;
  [[nodiscard]] Slopes angle_slopes(const Point& b) const noexcept;
  // point_after_angle, leaving in `last` the last point it evaluated.
  [[nodiscard]] double solve_angle(const Anchor& from, double angle_rad, double u_floor,
                                   double floor_angle_rad, double floor_torque,
                                   Point& last) const noexcept;
  // From an anchor to a later point b (finite u).
  [[nodiscard]] double time_to_point(const Anchor& a, const Point& b) const noexcept;
  [[nodiscard]] double angle_to_point(const Anchor& a, const Point& b) const noexcept;

  double q_ = 0;            // 4 R_m P, V^2
  double a_ = 0;            // A, N m per V of s
  double c_ = 0;            // C, N m
  double r_m_ = 0;          // R_m
  double time_scale_ = 0;   // I_eq / (2 k_t A)
  double angle_scale_ = 0;  // I_eq / (4 k_t^2 A)
  double heat_scale_ = 0;   // I_eq / (8 R_m k_t A)
  double inverse_a_ = 0;    // 1 / A
  double a_over_c_ = 0;     // A / C (0 when C = 0, where w = 0 and the series serve)
};

}  // namespace drivesweep
