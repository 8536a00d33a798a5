#pragma once
// What would make the rear axle roll at the front axle's speed, eq. (23): r_bw / R_b = r_fw / R_f.

#include "drivesweep/model/design.hpp"

namespace drivesweep {

// The rear (driven) pulley tooth count that satisfies eq. (23) with everything else kept:
// T_bp = T_bm * r_bw / (G K_front). Not rounded: round it to a buildable count.
[[nodiscard]] double rear_pulley_teeth_for_sync(const Design& d) noexcept;

// The rear wheel diameter in inches that satisfies eq. (23) with the pulleys kept:
// d_b = 2 G R_b K_front (in inches).
[[nodiscard]] double rear_wheel_diameter_for_sync_in(const Design& d) noexcept;

}  // namespace drivesweep
