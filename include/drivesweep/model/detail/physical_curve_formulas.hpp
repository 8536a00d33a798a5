#pragma once
// The physical curve's pieces (docs/physical-model.md, "Equations"; physical_curve.hpp) as
// templates on a double or eight lanes (native_lanes.hpp): PhysicalCurve and the batch evaluator
// call the same operations in the same order, so both compute the same bits. Branch-free.

#include "drivesweep/model/detail/lanes.hpp"

namespace drivesweep::physical_formulas {

// std::min(a, b) and std::max(a, b): the same comparisons (the lanes' are native_lanes.hpp's).
[[nodiscard, gnu::always_inline]] inline double min_of(double a, double b) noexcept {
  return b < a ? b : a;
}
[[nodiscard, gnu::always_inline]] inline double max_of(double a, double b) noexcept {
  return a < b ? b : a;
}

// condition ? if_true : if_false on masks (the lanes' are native_lanes.hpp's).
[[nodiscard, gnu::always_inline]] inline bool select_mask(bool condition, bool if_true,
                                                          bool if_false) noexcept {
  return condition ? if_true : if_false;
}

// The curve's five cut points (+infinity where one is absent) in ascending order, by the least
// sorting network for five: nine compare-exchanges, without a branch.
template <class Real>
[[gnu::always_inline]] inline void sort_cuts(Real (&cut)[5]) noexcept {
  const auto order = [](Real& a, Real& b) {
    const Real low = min_of(a, b);
    b = max_of(a, b);
    a = low;
  };
  order(cut[0], cut[1]);
  order(cut[3], cut[4]);
  order(cut[2], cut[4]);
  order(cut[2], cut[3]);
  order(cut[0], cut[3]);
  order(cut[0], cut[2]);
  order(cut[1], cut[4]);
  order(cut[1], cut[3]);
  order(cut[1], cut[2]);
}

// Full duty, pack sag included: I_1 = (V_oc - E) / (R_m + M R_b).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real full_duty_current(Real v, Real emf,
                                                                Real series_ohm) noexcept {
  return (v - emf) / series_ohm;
}

// The battery-current limit's I_3 = 2 P / (sqrt(E^2 + 4 R_m P) + E) (nothing cancels at high
// speed), from the square root's argument and the root.
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real battery_root_argument(Real emf, Real motor_ohm,
                                                                    Real power) noexcept {
  return emf * emf + 4.0 * motor_ohm * power;
}
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real battery_limited_current(Real power, Real emf,
                                                                      Real root) noexcept {
  return 2.0 * power / (root + emf);
}

// max(0, min(I_1, I_lim, I_3)), and the drive torque n eta k_t max(I_avail - I_0, 0).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real available_current(Real i1, Real phase_limit,
                                                                Real i3) noexcept {
  return max_of(min_of(min_of(i1, phase_limit), i3), Real{});
}
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real drive_torque(Real torque_per_amp, Real available,
                                                           Real no_load_current) noexcept {
  return torque_per_amp * max_of(available - no_load_current, Real{});
}

// The kind of segment at back-EMF E (SegmentKind's order as 0 to 3): traction-limited where the
// available current is at least I_T = I_0 + tau_limit / (n eta k_t) (or tau_limit <= 0), else
// the least piece's. Without a division or a root: with x = V_oc - E = I_1 (R_m + M R_b),
//   I_1 < I_lim  iff  x < I_lim (R_m + M R_b);
//   I_3 < I      iff  I (E + R_m I) > P (the power that I buys exceeds P), for I = I_lim, and for
//                     I = I_1 times (R_m + M R_b)^2: x (E (R_m + M R_b) + R_m x) > P (R_m + M
//                     R_b)^2;
//   I_1 >= I_T   iff  x >= I_T (R_m + M R_b);  I_3 >= I_T  iff  I_T (E + R_m I_T) <= P.
// Where a comparison ties, its answer is round-off's: the plain path and the lanes share this.
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real segment_kind(Real v, Real emf, Real series_ohm,
                                                           Real motor_ohm, Real power,
                                                           Real phase_limit, Real traction_current,
                                                           Real traction_torque,
                                                           Mask<Real> has_battery_limit) noexcept {
  const Real x = v - emf;
  const Mask<Real> full_duty = x < phase_limit * series_ohm;
  const Mask<Real> battery_below_full =
      x * (emf * series_ohm + motor_ohm * x) > power * (series_ohm * series_ohm);
  const Mask<Real> battery_below_phase = phase_limit * (emf + motor_ohm * phase_limit) > power;
  const Mask<Real> battery =
      has_battery_limit & select_mask(full_duty, battery_below_full, battery_below_phase);
  const Mask<Real> traction_on_battery =
      traction_current * (emf + motor_ohm * traction_current) <= power;
  const Mask<Real> traction_on_full = x >= traction_current * series_ohm;
  const Mask<Real> traction_on_phase = phase_limit >= traction_current;
  const Mask<Real> traction =
      (traction_torque <= 0.0) |
      select_mask(battery, traction_on_battery,
                  select_mask(full_duty, traction_on_full, traction_on_phase));
  const Real kind = select(battery, Real{} + 3.0, select(full_duty, Real{} + 2.0, Real{} + 1.0));
  return select(traction, Real{}, kind);
}

// The speed at which the available current falls to `current`: I_1 = I at
// E = V_oc - I (R_m + M R_b), I_3 = I at E = (P - R_m I^2) / I (with a battery limit and I > 0),
// the first of them; 0 where the phase limit is not above I.
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real speed_where_current_falls_to(
    Real current, Real v, Real series_ohm, Real motor_ohm, Real power, Real kt, Real phase_limit,
    Mask<Real> has_battery_limit) noexcept {
  const Real full_duty_emf = v - current * series_ohm;
  const Real emf = select(has_battery_limit & (current > 0.0),
                          min_of(full_duty_emf, (power - motor_ohm * current * current) / current),
                          full_duty_emf);
  return select(phase_limit > current, max_of(emf, Real{}) / kt, Real{});
}

}  // namespace drivesweep::physical_formulas
