#pragma once
// What a sprint costs the pack and the motors (docs/physical-model.md, "Metrics"): over the motion
// from rest to t_end, the largest pack current M I_b and the lowest pack voltage, the charge
// drawn (int M I_b dt), the energy drawn from the cells (int V_oc M I_b dt, the pack's internal
// loss included) and the heat in one motor's windings (int I_p^2 R_m dt). Each phase's
// integrals are exact closed forms (sprint_integrals.cpp); no quadrature, no time step.

#include "drivesweep/model/physical_motion.hpp"

namespace drivesweep {

struct SprintTotals {
  double peak_pack_current_a = 0;
  double min_pack_voltage_v = 0;
  double charge_c = 0;      // coulombs
  double energy_j = 0;      // from the cells
  double motor_heat_j = 0;  // one motor
};

// Precondition: t_end_s >= 0 and finite.
[[nodiscard]] SprintTotals sprint_totals(const PhysicalMotion& motion, double t_end_s) noexcept;
// The same to an instant of the motion (finite t_s), whose arc point it takes instead of solving
// for it again.
[[nodiscard]] SprintTotals sprint_totals(const PhysicalMotion& motion,
                                         const PhysicalMotion::Instant& end) noexcept;

// The same totals' charge_c alone (the same bits), without the rest's work.
[[nodiscard]] double sprint_charge_c(const PhysicalMotion& motion,
                                     const PhysicalMotion::Instant& end) noexcept;

// The totals from one ESC's share: int I_b dt (C), the largest I_b (A), and one motor's heat.
[[nodiscard]] SprintTotals sprint_totals_of_esc(const PhysicalConstants& c, double esc_charge_c,
                                                double peak_esc_current_a, double heat_j) noexcept;

}  // namespace drivesweep
