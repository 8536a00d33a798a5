#include "drivesweep/search/wheel_from_ride_height.hpp"

#include <cmath>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

std::string WheelFromRideHeight::expression() const {
  return std::string(other->name) + (shift_in >= 0 ? " + " : " - ") +
         format_value(std::fabs(shift_in));
}

std::optional<WheelFromRideHeight> wheel_from_ride_height(
    const Study& study, const SearchSpace& space, const std::function<bool(std::size_t)>& is_free) {
  const std::optional<RideHeight>& rh = study.constraints.ride_height;
  if (!rh) return std::nullopt;
  const ParameterInfo* front = find_parameter("front_wheel_diameter_in");
  const ParameterInfo* rear = find_parameter("rear_wheel_diameter_in");
  if (space.root(front) == space.root(rear)) return std::nullopt;
  const auto i_front = space.axis_of(front);
  const auto i_rear = space.axis_of(rear);
  const double two_offset = 2.0 * rh->rear_radius_minus_front_radius_in;
  WheelFromRideHeight w;
  if (i_rear && is_free(*i_rear)) {  // d_b = d_f + 2 offset
    w.dependent_axis = *i_rear;
    w.other = front;
    w.other_axis = i_front;
    w.shift_in = two_offset;
  } else if (i_front && is_free(*i_front)) {  // d_f = d_b - 2 offset
    w.dependent_axis = *i_front;
    w.other = rear;
    w.other_axis = i_rear;
    w.shift_in = -two_offset;
  } else {
    return std::nullopt;
  }
  w.dependent = space.axes()[w.dependent_axis].parameter;
  return w;
}

}  // namespace drivesweep
