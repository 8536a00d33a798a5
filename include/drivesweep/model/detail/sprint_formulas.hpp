#pragma once
// The sprint integrals' closed forms (sprint_integrals.cpp, docs/physical-model.md, "Metrics") as
// templates on a double or eight lanes (native_lanes.hpp): the plain path and the batch evaluator
// call the same operations in the same order, so both compute the same bits. Each is branch-free;
// the caller chooses among them.

#include "drivesweep/model/detail/lanes.hpp"

namespace drivesweep::sprint_formulas {

// One ESC's battery current at output power c: I_b = 2 c / (V_oc + sqrt(D)),
// root = sqrt(D) = sqrt(max(V_oc^2 - 4 M R_b c, 0)).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real esc_current(Real power, Real v, Real root) noexcept {
  return 2.0 * power / (v + root);
}

// One ESC's battery current at full duty: the ESC passes the phase current I_p straight through.
// Below the pack's maximum-power point, I_p <= V_oc / (2 M R_b), I_p is also the power balance's
// smaller root, and that root (`smaller_root`, as a limited segment computes it) is kept, to the
// bit; past it (2 M R_b I_p > V_oc, never without sag) the root is the other state, and I_p is
// taken.
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real full_duty_esc_current(Real phase_current,
                                                                    Real smaller_root, Real v,
                                                                    Real sag) noexcept {
  return select(2.0 * sag * phase_current > v, phase_current, smaller_root);
}

// int I_b dt over a flat phase of length tau whose ESC power grows linearly from p0 to p1 (sqrt(D)
// r0 to r1) on a pack of sag M R_b > 0: tau times the mean of I_b,
// (3 V_oc (d0 + d1) - 2 (d0^2 + d0 d1 + d1^2)) / (6 M R_b (r0 + r1)), d = 4 M R_b c / (V_oc + r).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real flat_sagging_charge(Real v, Real sag, Real p0,
                                                                  Real p1, Real r0, Real r1,
                                                                  Real tau) noexcept {
  const Real d0 = 4.0 * sag * p0 / (v + r0);
  const Real d1 = 4.0 * sag * p1 / (v + r1);
  return tau * (3.0 * v * (d0 + d1) - 2.0 * (d0 * d0 + d0 * d1 + d1 * d1)) /
         (6.0 * sag * (r0 + r1));
}

// The same without sag (I_b = c / V_oc, linear in time), and at the pack's maximum-power point
// throughout (I_b = V_oc / (2 M R_b)).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real flat_charge_without_sag(Real v, Real p0, Real p1,
                                                                      Real tau) noexcept {
  return 0.5 * (p0 + p1) / v * tau;
}
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real charge_at_maximum_power(Real v, Real sag,
                                                                      Real tau) noexcept {
  return v / (2.0 * sag) * tau;
}

// A full-duty phase, I_p = I_n + j0 exp(-tau/T): int I_p dt = I_n tau + j0 T g1 and
// R_m int I_p^2 dt = R_m (I_n^2 tau + 2 I_n j0 T g1 + j0^2 T g2 / 2), g1 = -expm1(-tau/T),
// g2 = -expm1(-2 tau/T).
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real full_duty_charge(Real balance, Real j0, Real t_c,
                                                               Real tau, Real g1) noexcept {
  return balance * tau + j0 * t_c * g1;
}
template <class Real>
[[nodiscard, gnu::always_inline]] inline Real full_duty_heat(Real r_m, Real balance, Real j0,
                                                             Real t_c, Real tau, Real g1,
                                                             Real g2) noexcept {
  return r_m * (balance * balance * tau + 2.0 * balance * j0 * t_c * g1 + 0.5 * j0 * j0 * t_c * g2);
}

}  // namespace drivesweep::sprint_formulas
