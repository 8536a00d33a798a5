#pragma once
// Which stock belt joins a motor pulley to a wheel pulley at the chassis's centre distance, and
// whether it fits there within the tensioner's travel (the "belts" constraint).

#include <limits>

#include "drivesweep/study/belt_drive.hpp"

namespace drivesweep {

struct BeltFit {
  double teeth = std::numeric_limits<double>::quiet_NaN();  // the chosen belt's length in teeth
  // The chosen belt's exact centre distance minus the chassis's, in inches.
  double center_error_in = std::numeric_limits<double>::quiet_NaN();
  bool fits = false;  // |center_error_in| <= the tolerance
};

// The stock belt whose exact centre distance over the two pulleys (open_belt_center_distance,
// pulleys not touching) is closest to belt.center_distance_in, ties to the shorter; none (NaN)
// when no stock belt is long enough to clear the pulleys.
[[nodiscard]] BeltFit fit_belt(const BeltDrive& belt, double pulley_teeth,
                               double motor_pulley_teeth) noexcept;

}  // namespace drivesweep
