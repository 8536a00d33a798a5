#pragma once
// The pivot turn in place (docs/match-model.md, "The pivot turn"): isotropic Coulomb friction and
// equal wheel loads. With a = L/2 and b = W_t/2 each wheel slips at the angle whose tangent is
// b/a from its rolling direction, so each side pushes with F_turn = mu m g a / sqrt(a^2 + b^2),
// a torque tau_turn = F_turn K at the motor; the body turns at Omega = c v_w with
// c = b / (a^2 + b^2) and v_w = K omega. Drive = scrub + yaw kinetic energy J Omega^2 / 2 makes
// the pivot the physical model's sprint of the wheels' surface over theta / c, with tau_turn +
// tau_rr in place of tau_rr and the side's mass replaced by m_t = J c^2 / 2 in I_eq.

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/physical_curve.hpp"

namespace drivesweep {

struct PivotGeometry {
  double turn_rate_per_surface_m = 0;  // c = b / (a^2 + b^2), rad of yaw per metre of surface
  double scrub_share = 0;              // a / sqrt(a^2 + b^2): F_turn = scrub_share mu m g
  double yaw_mass_kg = 0;              // m_t = J c^2 / 2, per side
};

// Precondition: d.has_footprint().
[[nodiscard]] PivotGeometry pivot_geometry(const Design& d) noexcept;

// The constants of the wheels' surface's sprint in a pivot, from the straight line's `straight`
// (physical_constants(d, dc, axle)): tau_turn + tau_rr resists, m_t replaces m in I_eq.
[[nodiscard]] PhysicalConstants pivot_constants(const Design& d, const DriveConstants& dc,
                                                const PhysicalConstants& straight,
                                                const PivotGeometry& g) noexcept;

// tau_turn = F_turn K, N m at the motor (per side).
[[nodiscard]] double pivot_scrub_torque(const PhysicalConstants& straight,
                                        const PivotGeometry& g) noexcept;

}  // namespace drivesweep
