#pragma once
// The "belts" constraint (docs/study-format.md): per axle, the timing belt that joins the
// motor pulley to the wheel pulley at the chassis's fixed centre distance, from a stock list.

#include <optional>
#include <vector>

#include "drivesweep/model/metrics.hpp"

namespace drivesweep {

struct BeltDrive {
  double pitch_mm = 5.0;
  double center_distance_in = 0;      // between the motor-pulley and wheel-pulley shafts
  std::vector<double> lengths_teeth;  // the stock belts, ascending; empty: "any" whole count
  double tolerance_in = 0;            // how far a belt's centre distance may be from the chassis's

  [[nodiscard]] bool any_length() const noexcept { return lengths_teeth.empty(); }
};

struct Belts {
  std::optional<BeltDrive> front, rear;
};

// Whether a belt metric (is_belt_metric) is the front belt's.
[[nodiscard]] constexpr bool is_front_belt_metric(Metric m) noexcept {
  return m == Metric::front_belt_teeth || m == Metric::front_belt_center_error_in;
}

// Whether `belts` constrains the axle of belt metric m, which it then sets.
[[nodiscard]] inline bool sets_belt_metric(const std::optional<Belts>& belts, Metric m) noexcept {
  return belts && (is_front_belt_metric(m) ? belts->front : belts->rear).has_value();
}

}  // namespace drivesweep
