#include "drivesweep/model/belt_geometry.hpp"

#include <cmath>
#include <limits>

#include "drivesweep/model/units.hpp"

namespace drivesweep {

double pulley_pitch_radius(double teeth, double pitch) noexcept {
  return teeth * pitch / (2.0 * units::kPi);
}

double open_belt_length(double big_radius, double small_radius, double center_distance) noexcept {
  const double d = big_radius - small_radius;
  const double c = center_distance;
  return 2.0 * std::sqrt(c * c - d * d) + units::kPi * (big_radius + small_radius) +
         2.0 * d * std::asin(d / c);
}

double open_belt_center_distance(double big_radius, double small_radius, double length) noexcept {
  const double d = std::fabs(big_radius - small_radius);
  // L(C) rises from L(R + r) and L(C) > 2 (C - d) + pi (R + r), so the root lies in
  // (R + r, length / 2 + d].
  double lo = big_radius + small_radius;
  double hi = length / 2.0 + d;
  if (!(open_belt_length(big_radius, small_radius, lo) < length)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // Newton's method on L(C) - length, kept inside the bracket by bisection.
  double c = 0.5 * (lo + hi);
  for (int i = 0; i < 200; ++i) {
    const double f = open_belt_length(big_radius, small_radius, c) - length;
    if (f == 0.0) return c;
    (f < 0.0 ? lo : hi) = c;
    const double slope = 2.0 * std::sqrt(c * c - d * d) / c;
    double next = c - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - c) <= 4.0 * std::numeric_limits<double>::epsilon() * c) return next;
    c = next;
  }
  return c;
}

}  // namespace drivesweep
