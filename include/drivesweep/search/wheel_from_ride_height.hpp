#pragma once
// The ride-height constraint solved for one wheel (spec Section 4): d_b = d_f + 2 * offset, so
// the rear wheel diameter follows from the front one, or the front from the rear when only the
// front is free. The buildable search builds only the values of the dependent wheel near it;
// the continuous problem, at tolerance 0, computes the dependent wheel and drops its variable.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

struct WheelFromRideHeight {
  const ParameterInfo* dependent = nullptr;  // the parameter of the dependent wheel's axis
  const ParameterInfo* other = nullptr;      // the wheel it follows from
  std::size_t dependent_axis = 0;            // in SearchSpace::axes()
  std::optional<std::size_t> other_axis;     // none when the other wheel does not vary
  double shift_in = 0;                       // dependent = other + shift_in, +-2 offset

  [[nodiscard]] double dependent_value(const Design& d) const noexcept {
    return d.*other->member + shift_in;
  }
  // The right-hand side of dependent = other + shift_in: "front_wheel_diameter_in + 1".
  [[nodiscard]] std::string expression() const;
};

// The rear wheel when its axis is free (is_free(axis index)), else the front; nullopt without a
// ride-height constraint, when both wheels take one value (a same_as link), or when neither
// wheel has a free axis.
[[nodiscard]] std::optional<WheelFromRideHeight> wheel_from_ride_height(
    const Study& study, const SearchSpace& space, const std::function<bool(std::size_t)>& is_free);

}  // namespace drivesweep
