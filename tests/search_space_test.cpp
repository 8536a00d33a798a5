// Tests of SearchSpace (src/search/search_space.cpp), the design space an NLopt search moves in:
// its axes and their buildable values, the grid-index strides, the links and the base design.
// Expected values are the study's own numbers written out here, the strides and counts from
// hand products, and the grid order from nested loops written here.

#include "drivesweep/search/search_space.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::study_from;

const ParameterInfo* p(const char* name) { return find_parameter(name); }

// In parameter_table order: current (list, 3), gearbox (continuous), front wheel (linspace,
// 4), front pulley (a tooth-count interval: 13..16, 4 values), rear wheel (range, 2), rear pulley
// (same_as the front pulley), rear motor pulley (one value: the base).
constexpr const char* kMixed = R"({
  "parameters": {
    "rear_motor_pulley_teeth": [24],
    "rear_wheel_diameter_in": {"from": 3, "to": 3.5, "step": 0.5},
    "rear_pulley_teeth": {"same_as": "front_pulley_teeth"},
    "front_pulley_teeth": {"from": 13, "to": 16},
    "front_wheel_diameter_in": {"from": 2, "to": 3.5, "count": 4},
    "gearbox_reduction": {"from": 10, "to": 20},
    "current_limit_a": [80, 40, 60]
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "search": {"method": "nlopt"}
})";

TEST(SearchSpace, AxesAreTheVaryingParametersInTableOrderWithTheirBuildableValues) {
  const Study study = study_from(kMixed);
  const SearchSpace space(study);
  const auto& axes = space.axes();
  ASSERT_EQ(axes.size(), 5u);
  EXPECT_EQ(axes[0].parameter, p("current_limit_a"));
  EXPECT_FALSE(axes[0].continuous);
  EXPECT_EQ(axes[0].values, (std::vector<double>{80, 40, 60}));  // the study's order
  EXPECT_EQ(axes[0].lo, 40);
  EXPECT_EQ(axes[0].hi, 80);

  EXPECT_EQ(axes[1].parameter, p("gearbox_reduction"));
  EXPECT_TRUE(axes[1].continuous);
  EXPECT_TRUE(axes[1].values.empty());
  EXPECT_EQ(axes[1].lo, 10);
  EXPECT_EQ(axes[1].hi, 20);

  EXPECT_EQ(axes[2].parameter, p("front_wheel_diameter_in"));
  EXPECT_EQ(axes[2].values, (std::vector<double>{2, 2.5, 3, 3.5}));

  // Teeth are whole: a tooth-count interval is its whole numbers, a discrete axis.
  EXPECT_EQ(axes[3].parameter, p("front_pulley_teeth"));
  EXPECT_FALSE(axes[3].continuous);
  EXPECT_EQ(axes[3].values, (std::vector<double>{13, 14, 15, 16}));
  EXPECT_EQ(axes[3].lo, 13);
  EXPECT_EQ(axes[3].hi, 16);

  EXPECT_EQ(axes[4].parameter, p("rear_wheel_diameter_in"));
  EXPECT_EQ(axes[4].values, (std::vector<double>{3, 3.5}));

  EXPECT_TRUE(space.has_continuous());
  EXPECT_TRUE(space.has_discrete());
}

TEST(SearchSpace, StridesWeighTheDiscreteAxesLastFastestAndSkipTheContinuousOnes) {
  const SearchSpace space(study_from(kMixed));
  const auto& axes = space.axes();
  ASSERT_EQ(axes.size(), 5u);
  EXPECT_EQ(axes[4].stride, 1u);            // rear wheel
  EXPECT_EQ(axes[3].stride, 2u);            // front pulley: 2 rear wheels
  EXPECT_EQ(axes[2].stride, 4u * 2u);       // front wheel: 4 pulleys x 2 rear wheels
  EXPECT_EQ(axes[1].stride, 0u);            // the continuous gearbox has no grid index
  EXPECT_EQ(axes[0].stride, 4u * 4u * 2u);  // current: 4 wheels x 4 pulleys x 2 rear wheels
  EXPECT_EQ(space.discrete_count(), std::uint64_t{3 * 4 * 4 * 2});
  EXPECT_EQ(space.discrete_size(), 96.0);
}

TEST(SearchSpace, LinkedParametersTakeTheirRootsAxisAndValue) {
  const Study study = study_from(kMixed);
  const SearchSpace space(study);
  EXPECT_EQ(space.root(p("rear_pulley_teeth")), p("front_pulley_teeth"));
  EXPECT_EQ(space.root(p("front_pulley_teeth")), p("front_pulley_teeth"));
  ASSERT_TRUE(space.axis_of(p("rear_pulley_teeth")).has_value());
  EXPECT_EQ(*space.axis_of(p("rear_pulley_teeth")), 3u);
  EXPECT_FALSE(space.axis_of(p("rear_motor_pulley_teeth")).has_value());  // one value
  EXPECT_FALSE(space.axis_of(p("total_weight_lb")).has_value());          // not in the study
  Design d = space.base();
  d.front_pulley_teeth = 15;
  space.apply_links(d);
  EXPECT_EQ(d.rear_pulley_teeth, 15);
}

TEST(SearchSpace, SingleValuesAndLinksAreAppliedToTheBase) {
  const SearchSpace space(study_from(kMixed));
  const Design& base = space.base();
  EXPECT_EQ(base.rear_motor_pulley_teeth, 24);                 // a one-value list
  EXPECT_EQ(base.rear_pulley_teeth, base.front_pulley_teeth);  // the link
  EXPECT_EQ(base.total_weight_lb, Design{}.total_weight_lb);   // Table 5 where not named
}

TEST(SearchSpace, LinkChainsEndAtTheParameterWithValuesOfItsOwn) {
  const Study study = study_from(R"({
    "parameters": {"front_motor_pulley_teeth": [24, 30],
                   "rear_motor_pulley_teeth": {"same_as": "front_pulley_teeth"},
                   "front_pulley_teeth": {"same_as": "front_motor_pulley_teeth"}},
    "objective": {"maximize": "top_speed_mph"}, "search": {"method": "nlopt"}})");
  const SearchSpace space(study);
  ASSERT_EQ(space.axes().size(), 1u);
  EXPECT_EQ(space.root(p("rear_motor_pulley_teeth")), p("front_motor_pulley_teeth"));
  EXPECT_EQ(*space.axis_of(p("rear_motor_pulley_teeth")), 0u);
  Design d = space.base();
  d.front_motor_pulley_teeth = 30;
  space.apply_links(d);
  EXPECT_EQ(d.front_pulley_teeth, 30);
  EXPECT_EQ(d.rear_motor_pulley_teeth, 30);
  EXPECT_FALSE(space.has_continuous());
  EXPECT_EQ(space.discrete_count(), 2u);
}

TEST(SearchSpace, AContinuousIntervalOfOnePointIsAFixedValue) {
  const SearchSpace space(study_from(R"({
    "parameters": {"gearbox_reduction": {"from": 17, "to": 17}, "current_limit_a": [40, 60]},
    "objective": {"maximize": "top_speed_mph"}, "search": {"method": "nlopt"}})"));
  ASSERT_EQ(space.axes().size(), 1u);
  EXPECT_EQ(space.axes()[0].parameter, p("current_limit_a"));
  EXPECT_EQ(space.base().gearbox_reduction, 17);
  EXPECT_FALSE(space.has_continuous());
}

// For a study with discrete axes only, the grid index the strides give is the grid's: the
// design at index i of the raw grid is the one whose digits, weighted by the strides, sum to i.
TEST(SearchSpace, GridIndexOverTheDiscreteAxesIsTheGridsOwn) {
  const Study study = study_from(R"({
    "parameters": {"current_limit_a": [80, 40], "front_wheel_diameter_in": [2, 3, 2.5],
                   "rear_pulley_teeth": {"from": 26, "to": 30, "step": 2}},
    "objective": {"maximize": "top_speed_mph"}, "search": {"method": "grid"}})");
  const SearchSpace space(study);
  const Grid grid(study);
  ASSERT_EQ(space.axes().size(), 3u);
  ASSERT_EQ(grid.size(), space.discrete_count());
  std::uint64_t index = 0;
  for (double amps : {80.0, 40.0}) {
    for (double wheel : {2.0, 3.0, 2.5}) {
      for (double teeth : {26.0, 28.0, 30.0}) {
        SCOPED_TRACE(index);
        const Design d = grid.design_at(index);
        EXPECT_EQ(d.current_limit_a, amps);
        EXPECT_EQ(d.front_wheel_diameter_in, wheel);
        EXPECT_EQ(d.rear_pulley_teeth, teeth);
        std::uint64_t from_strides = 0;
        for (const SpaceAxis& a : space.axes()) {
          std::size_t digit = 0;
          while (a.values[digit] != d.*a.parameter->member) ++digit;
          from_strides += digit * a.stride;
        }
        EXPECT_EQ(from_strides, index);
        ++index;
      }
    }
  }
  EXPECT_EQ(index, 18u);
}

}  // namespace
}  // namespace drivesweep
