#include "support/by_hand.hpp"

#include <cmath>

namespace drivesweep::test {

using namespace spec_units;

double k_front_by_hand(const Design& d) {
  return (d.front_wheel_diameter_in / 2 * kIn) /
         (d.gearbox_reduction * (d.front_pulley_teeth / d.front_motor_pulley_teeth));
}

double k_rear_by_hand(const Design& d) {
  return (d.rear_wheel_diameter_in / 2 * kIn) /
         (d.gearbox_reduction * (d.rear_pulley_teeth / d.rear_motor_pulley_teeth));
}

double mismatch_percent_by_hand(const Design& d) {
  return 100 * std::fabs(k_front_by_hand(d) - k_rear_by_hand(d)) / k_front_by_hand(d);
}

double rounded_to_40_bits(double x) {
  if (x == 0 || !std::isfinite(x)) return x;
  int e = 0;
  static_cast<void>(std::frexp(x, &e));
  const double c = std::ldexp(1.0, e + 12);
  const double r = (std::fabs(x) + c) - c;
  return x < 0 ? -r : r;
}

}  // namespace drivesweep::test
