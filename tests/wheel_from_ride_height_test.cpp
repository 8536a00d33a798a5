// Tests of wheel_from_ride_height: the ride height d_b = d_f + 2 * offset solved for one wheel
// (spec Section 4), the rule the buildable search's lookup and the continuous problem's
// elimination share. Expected wheels, shifts and values are worked out here from the offsets.

#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/search/wheel_from_ride_height.hpp"
#include "drivesweep/study/study_loader.hpp"

namespace drivesweep {
namespace {

Study study_from(const std::string& parameters, const std::string& constraints) {
  return load_study(parse_json_text(R"({"parameters": )" + parameters + R"(, "constraints": )" +
                                        constraints +
                                        R"(, "objective": {"maximize": "top_speed_mph"}})",
                                    "wheels.json"));
}

constexpr std::string_view kHalfInch =
    R"({"ride_height": {"rear_radius_minus_front_radius_in": 0.5}})";

// The index of the axis named `name` in the space, found by scanning.
std::optional<std::size_t> axis_named(const SearchSpace& space, std::string_view name) {
  for (std::size_t i = 0; i < space.axes().size(); ++i) {
    if (space.axes()[i].parameter->name == name) return i;
  }
  return std::nullopt;
}

bool every_axis(std::size_t) { return true; }

TEST(WheelFromRideHeight, TheRearWheelFollowsTheFrontWhenBothVary) {
  const Study s = study_from(
      R"({"front_wheel_diameter_in": [2, 2.5, 3], "rear_wheel_diameter_in": [3, 3.5, 4]})",
      std::string(kHalfInch));
  const SearchSpace space(s);
  const auto w = wheel_from_ride_height(s, space, every_axis);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->dependent->name, "rear_wheel_diameter_in");
  EXPECT_EQ(w->other->name, "front_wheel_diameter_in");
  EXPECT_EQ(w->dependent_axis, axis_named(space, "rear_wheel_diameter_in"));
  EXPECT_EQ(w->other_axis, axis_named(space, "front_wheel_diameter_in"));
  EXPECT_EQ(w->shift_in, 1.0);  // twice the 0.5 in radius offset
  EXPECT_EQ(w->expression(), "front_wheel_diameter_in + 1");
  Design d;
  d.front_wheel_diameter_in = 2.75;
  EXPECT_EQ(w->dependent_value(d), 3.75);
}

TEST(WheelFromRideHeight, TheFrontWheelFollowsTheRearWhenOnlyTheFrontIsFree) {
  const Study s = study_from(R"({"front_wheel_diameter_in": [2, 2.5, 3]})",
                             R"({"ride_height": {"rear_radius_minus_front_radius_in": 0.25}})");
  const SearchSpace space(s);
  const auto w = wheel_from_ride_height(s, space, every_axis);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->dependent->name, "front_wheel_diameter_in");
  EXPECT_EQ(w->other->name, "rear_wheel_diameter_in");
  EXPECT_FALSE(w->other_axis);  // the rear wheel keeps its Table 5 value
  EXPECT_EQ(w->shift_in, -0.5);
  EXPECT_EQ(w->expression(), "rear_wheel_diameter_in - 0.5");
  EXPECT_EQ(w->dependent_value(Design{}), 3.0);  // Table 5 rear wheel 3.5 in, less 0.5
}

TEST(WheelFromRideHeight, AFrontWheelFollowsWhenTheRearAxisIsNotFree) {
  const Study s = study_from(
      R"({"front_wheel_diameter_in": [2, 2.5, 3], "rear_wheel_diameter_in": [3, 3.5, 4]})",
      std::string(kHalfInch));
  const SearchSpace space(s);
  const std::optional<std::size_t> rear = axis_named(space, "rear_wheel_diameter_in");
  const auto w = wheel_from_ride_height(s, space, [&](std::size_t i) { return i != rear; });
  ASSERT_TRUE(w);
  EXPECT_EQ(w->dependent->name, "front_wheel_diameter_in");
  EXPECT_EQ(w->other_axis, rear);
  EXPECT_EQ(w->shift_in, -1.0);
  const auto none = wheel_from_ride_height(s, space, [](std::size_t) { return false; });
  EXPECT_FALSE(none);
}

TEST(WheelFromRideHeight, NothingFollowsWithoutARideHeightOrAVaryingWheel) {
  const std::string both =
      R"({"front_wheel_diameter_in": [2, 3], "rear_wheel_diameter_in": [3, 4]})";
  const Study unconstrained = study_from(both, "{}");
  EXPECT_FALSE(wheel_from_ride_height(unconstrained, SearchSpace(unconstrained), every_axis));
  const Study fixed_wheels =
      study_from(R"({"gearbox_reduction": [15, 19]})", std::string(kHalfInch));
  EXPECT_FALSE(wheel_from_ride_height(fixed_wheels, SearchSpace(fixed_wheels), every_axis));
}

TEST(WheelFromRideHeight, NothingFollowsWhenTheWheelsAreLinked) {
  const Study s = study_from(
      R"({"front_wheel_diameter_in": [2, 3], "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"}})",
      std::string(kHalfInch));
  EXPECT_FALSE(wheel_from_ride_height(s, SearchSpace(s), every_axis));
}

}  // namespace
}  // namespace drivesweep
