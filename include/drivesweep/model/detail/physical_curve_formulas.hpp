#pragma once
// The physical curve's pieces (physical-model.md, "Equations"; physical_curve.hpp) as templates
// on a double or eight lanes (lanes.hpp): PhysicalCurve and the batch evaluator call the same
// operations in the same order, so both compute the same bits. Branch-free.

#include "drivesweep/model/detail/lanes.hpp"

namespace drivesweep::physical_formulas {

// std::min(a, b) and std::max(a, b): the same comparisons, on a double or lane by lane (where
// x86 has each as one instruction).
[[nodiscard, gnu::always_inline]] inline double min_of(double a, double b) noexcept {
  return b < a ? b : a;
}
[[nodiscard, gnu::always_inline]] inline LaneDoubles min_of(LaneDoubles a, LaneDoubles b) noexcept {
  return b < a ? b : a;
}
[[nodiscard, gnu::always_inline]] inline double max_of(double a, double b) noexcept {
  return a < b ? b : a;
}
[[nodiscard, gnu::always_inline]] inline LaneDoubles max_of(LaneDoubles a, LaneDoubles b) noexcept {
  return a < b ? b : a;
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
