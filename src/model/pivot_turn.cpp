#include "drivesweep/model/pivot_turn.hpp"

#include <cmath>

#include "drivesweep/model/match.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {

PivotGeometry pivot_geometry(const Design& d) noexcept {
  const double a = 0.5 * d.wheelbase_in * units::kMetresPerInch;
  const double b = 0.5 * d.track_width_in * units::kMetresPerInch;
  const double squared = a * a + b * b;
  PivotGeometry g;
  g.turn_rate_per_surface_m = b / squared;
  g.scrub_share = a / std::sqrt(squared);
  g.yaw_mass_kg = 0.5 * yaw_inertia(d) * g.turn_rate_per_surface_m * g.turn_rate_per_surface_m;
  return g;
}

// tau_limit = mu m g K, so F_turn K = scrub_share tau_limit.
double pivot_scrub_torque(const PhysicalConstants& straight, const PivotGeometry& g) noexcept {
  return g.scrub_share * straight.traction_limit_torque_nm;
}

PhysicalConstants pivot_constants(const Design& d, const DriveConstants& dc,
                                  const PhysicalConstants& straight,
                                  const PivotGeometry& g) noexcept {
  PhysicalConstants c = straight;
  const double k = straight.k_sys_m_per_rad;
  c.rolling_torque_nm = pivot_scrub_torque(straight, g) + straight.rolling_torque_nm;
  // As physical_constants: the pulleys and one rotor (eq. 44), and the side's other n - 1 rotors.
  c.inertia_eq_kg_m2 = g.yaw_mass_kg * k * k + dc.extra_inertia_kg_m2 +
                       (d.motors_per_side - 1.0) * d.rotor_inertia_kg_m2;
  return c;
}

}  // namespace drivesweep
