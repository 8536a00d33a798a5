#pragma once
// The geometry of an open (uncrossed) timing belt over two pulleys: its pitch length from the
// pulleys' pitch radii and their centre distance, and the centre distance a belt of a given
// length sets. Any one length unit throughout.

namespace drivesweep {

// The pitch radius of a pulley of `teeth` teeth for a belt of `pitch`: N p / (2 pi).
[[nodiscard]] double pulley_pitch_radius(double teeth, double pitch) noexcept;

// The exact open-belt pitch length over pulleys of pitch radii R and r at centre distance C:
//   L = 2 sqrt(C^2 - (R - r)^2) + pi (R + r) + 2 (R - r) asin((R - r) / C),
// which is symmetric in R and r. Precondition: C > |R - r|.
[[nodiscard]] double open_belt_length(double big_radius, double small_radius,
                                      double center_distance) noexcept;

// The centre distance C > R + r (pulleys that do not touch) at which an open belt of pitch
// length `length` runs over pulleys of pitch radii R and r: the root of open_belt_length, which
// rises with C (dL/dC = 2 sqrt(C^2 - (R - r)^2) / C), to round-off. NaN when no such C exists
// (the belt is no longer than at C = R + r).
[[nodiscard]] double open_belt_center_distance(double big_radius, double small_radius,
                                               double length) noexcept;

}  // namespace drivesweep
