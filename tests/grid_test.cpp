// Tests of the raw grid: its size, the order of design_at (nested loops over the varying
// parameters in parameter_table order, the last one fastest) and the same_as links. Expected
// designs come from nested loops written out here over the values each study lists.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/grid_cursor.hpp"
#include "support/paths.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::study_from;

// Every field of the two designs is the same double.
::testing::AssertionResult same_design(const Design& got, const Design& want) {
  for (const ParameterInfo& p : parameter_table()) {
    if (!(got.*p.member == want.*p.member)) {
      return ::testing::AssertionFailure() << std::setprecision(17) << p.name << ": got "
                                           << got.*p.member << ", want " << want.*p.member;
    }
  }
  return ::testing::AssertionSuccess();
}

std::vector<std::string> varying_names(const Grid& grid) {
  std::vector<std::string> out;
  for (const ParameterAxis* a : grid.varying()) out.emplace_back(a->parameter->name);
  return out;
}

// Lists out of order, a range, a linspace, a scalar and a one-value list; the study names
// them in an order unlike parameter_table's.
constexpr std::string_view kMixedAxes = R"({
  "name": "mixed-axes",
  "parameters": {
    "rear_wheel_diameter_in": {"from": 3, "to": 4, "count": 3},
    "front_pulley_teeth": [24, 18],
    "current_limit_a": [90, 50, 70],
    "gearbox_reduction": [19],
    "total_weight_lb": 28,
    "front_wheel_diameter_in": {"from": 2, "to": 3, "step": 0.5},
    "speed_factor": [0.9, 0.8]
  },
  "objective": {"maximize": "top_speed_mph"}
})";

TEST(Grid, SizeIsTheProductOfTheVaryingAxesOnly) {
  const Study study = study_from(kMixedAxes);
  const Grid grid(study);
  // current_limit_a 3 x speed_factor 2 x front wheel 3 x front pulley 2 x rear wheel 3; the
  // scalar and the one-value list do not vary.
  EXPECT_EQ(grid.size(), std::uint64_t{3 * 2 * 3 * 2 * 3});
  EXPECT_EQ(raw_grid_size(study), 108.0);
}

TEST(Grid, VaryingAxesAreListedInParameterTableOrder) {
  const Study study = study_from(kMixedAxes);  // outlives the grid, which refers to its axes
  const Grid grid(study);
  EXPECT_EQ(varying_names(grid),
            (std::vector<std::string>{"current_limit_a", "speed_factor", "front_wheel_diameter_in",
                                      "front_pulley_teeth", "rear_wheel_diameter_in"}));
}

// kMixedAxes' designs in index order, from nested loops written out here.
std::vector<Design> mixed_axes_in_loop_order() {
  std::vector<Design> out;
  for (double current : {90.0, 50.0, 70.0}) {
    for (double speed_factor : {0.9, 0.8}) {
      for (double front_wheel : {2.0, 2.5, 3.0}) {
        for (double front_pulley : {24.0, 18.0}) {
          for (double rear_wheel : {3.0, 3.5, 4.0}) {
            Design d;
            d.total_weight_lb = 28;
            d.gearbox_reduction = 19;
            d.current_limit_a = current;
            d.speed_factor = speed_factor;
            d.front_wheel_diameter_in = front_wheel;
            d.front_pulley_teeth = front_pulley;
            d.rear_wheel_diameter_in = rear_wheel;
            out.push_back(d);
          }
        }
      }
    }
  }
  return out;
}

TEST(Grid, DesignAtEveryIndexFollowsNestedLoopsWithTheLastParameterFastest) {
  const Study study = study_from(kMixedAxes);  // outlives the grid, which refers to its axes
  const Grid grid(study);
  const std::vector<Design> want = mixed_axes_in_loop_order();
  for (std::uint64_t index = 0; index < want.size(); ++index) {
    EXPECT_TRUE(same_design(grid.design_at(index), want[index])) << "index " << index;
  }
  EXPECT_EQ(want.size(), grid.size());
}

TEST(Grid, DesignAtIntoAnExistingDesignOverwritesEveryField) {
  const Study study = study_from(kMixedAxes);  // outlives the grid, which refers to its axes
  const Grid grid(study);
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    Design out;
    for (const ParameterInfo& p : parameter_table()) out.*p.member = 12345.0;
    grid.design_at(i, out);
    EXPECT_TRUE(same_design(out, grid.design_at(i))) << "index " << i;
  }
}

// front_pulley_teeth -> rear_pulley_teeth -> rear_motor_pulley_teeth: a chain whose first link
// comes before its source in parameter_table, so copying links in table order one step at a
// time would copy a stale value.
constexpr std::string_view kChain = R"({
  "name": "chain",
  "parameters": {
    "current_limit_a": [60, 80],
    "front_wheel_diameter_in": [2.5, 2],
    "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"},
    "front_pulley_teeth": {"same_as": "rear_pulley_teeth"},
    "rear_pulley_teeth": {"same_as": "rear_motor_pulley_teeth"},
    "rear_motor_pulley_teeth": [36, 24, 30]
  },
  "objective": {"maximize": "top_speed_mph"}
})";

TEST(Grid, SameAsAxesDoNotMultiplyTheSize) {
  const Study study = study_from(kChain);
  const Grid grid(study);
  EXPECT_EQ(grid.size(), std::uint64_t{2 * 2 * 3});
  EXPECT_EQ(raw_grid_size(study), 12.0);
  EXPECT_EQ(varying_names(grid),
            (std::vector<std::string>{"current_limit_a", "front_wheel_diameter_in",
                                      "rear_motor_pulley_teeth"}));
}

TEST(Grid, SameAsChainCopiesTheValueAtItsEnd) {
  const Study study = study_from(kChain);  // outlives the grid, which refers to its axes
  const Grid grid(study);
  std::uint64_t index = 0;
  for (double current : {60.0, 80.0}) {
    for (double front_wheel : {2.5, 2.0}) {
      for (double motor_pulley : {36.0, 24.0, 30.0}) {
        Design want;
        want.current_limit_a = current;
        want.front_wheel_diameter_in = front_wheel;
        want.rear_wheel_diameter_in = front_wheel;
        want.rear_motor_pulley_teeth = motor_pulley;
        want.rear_pulley_teeth = motor_pulley;
        want.front_pulley_teeth = motor_pulley;
        EXPECT_TRUE(same_design(grid.design_at(index), want)) << "index " << index;
        ++index;
      }
    }
  }
  EXPECT_EQ(index, grid.size());
}

TEST(Grid, ApplyLinksCopiesEachSourceIntoItsTargets) {
  const Study study = study_from(kChain);  // outlives the grid, which refers to its axes
  const Grid grid(study);
  Design d;
  d.rear_motor_pulley_teeth = 17;
  d.front_wheel_diameter_in = 3.25;
  grid.apply_links(d);
  EXPECT_EQ(d.rear_pulley_teeth, 17.0);
  EXPECT_EQ(d.front_pulley_teeth, 17.0);
  EXPECT_EQ(d.rear_wheel_diameter_in, 3.25);
  EXPECT_EQ(d.front_motor_pulley_teeth, Design{}.front_motor_pulley_teeth);  // not linked
}

// Links to parameters the study leaves at the Table 5 default or sets to one value. The
// defaults of target and source differ (speed_factor 0.85 vs efficiency 0.80, front 20 vs
// rear 28 teeth), so a link that was ignored would show.
constexpr std::string_view kLinksToFixedValues = R"({
  "name": "links-to-fixed",
  "parameters": {
    "current_limit_a": [80, 40, 60],
    "speed_factor": {"same_as": "drivetrain_efficiency"},
    "front_pulley_teeth": {"same_as": "rear_pulley_teeth"},
    "front_motor_pulley_teeth": 24,
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"}
  },
  "objective": {"maximize": "top_speed_mph"}
})";

TEST(Grid, SameAsAParameterLeftAtItsDefaultOrAScalarCopiesThatValue) {
  const Study study =
      study_from(kLinksToFixedValues);  // outlives the grid, which refers to its axes
  const Grid grid(study);
  ASSERT_EQ(grid.size(), std::uint64_t{3});
  std::uint64_t index = 0;
  for (double current : {80.0, 40.0, 60.0}) {
    Design want;
    want.current_limit_a = current;
    want.speed_factor = 0.80;      // Table 5 drivetrain efficiency
    want.front_pulley_teeth = 28;  // Table 5 rear pulley
    want.front_motor_pulley_teeth = 24;
    want.rear_motor_pulley_teeth = 24;
    EXPECT_TRUE(same_design(grid.design_at(index), want)) << "index " << index;
    ++index;
  }
}

TEST(Grid, StudyWithNothingVaryingHasOneDesignTheBase) {
  const Study study = study_from(R"({
    "name": "one-design",
    "parameters": {"gearbox_reduction": 15, "front_wheel_diameter_in": [3],
                   "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"}},
    "objective": {"maximize": "top_speed_mph"}
  })");
  const Grid grid(study);
  EXPECT_EQ(grid.size(), std::uint64_t{1});
  EXPECT_TRUE(grid.varying().empty());
  Design want;
  want.gearbox_reduction = 15;
  want.front_wheel_diameter_in = 3;
  want.rear_wheel_diameter_in = 3;
  EXPECT_TRUE(same_design(grid.design_at(0), want));
}

TEST(Grid, ShippedSweepHasTheProductOfItsRanges) {
  const Study study = load_study_file(test::study_path("shear-force-sweep.json"));
  const Grid grid(study);
  // Driven pulleys 12..40 (29 each), wheels 1.5..4.5 step 0.25 (13 each), current 40..100
  // step 10 (7); gearbox [19] and the motor pulleys do not vary.
  EXPECT_EQ(grid.size(), std::uint64_t{7} * 13 * 29 * 13 * 29);
  EXPECT_EQ(raw_grid_size(study), 7.0 * 13 * 29 * 13 * 29);
  const Design last = grid.design_at(grid.size() - 1);
  EXPECT_EQ(last.current_limit_a, 100.0);
  EXPECT_EQ(last.front_wheel_diameter_in, 4.5);
  EXPECT_EQ(last.front_pulley_teeth, 40.0);
  EXPECT_EQ(last.rear_wheel_diameter_in, 4.5);
  EXPECT_EQ(last.rear_pulley_teeth, 40.0);
  EXPECT_EQ(last.rear_motor_pulley_teeth, 30.0);
  const Design second = grid.design_at(1);
  EXPECT_EQ(second.current_limit_a, 40.0);
  EXPECT_EQ(second.rear_pulley_teeth, 13.0);  // the last varying parameter moves first
  EXPECT_EQ(second.rear_wheel_diameter_in, 1.5);
}

TEST(GridCursor, FromAnyStartWalksTheNestedLoopsToTheEnd) {
  const Study study = study_from(kMixedAxes);
  const Grid grid(study);
  const std::vector<Design> want = mixed_axes_in_loop_order();
  ASSERT_EQ(want.size(), grid.size());
  for (std::uint64_t start = 0; start < grid.size(); ++start) {
    GridCursor cursor(grid, start);
    for (std::uint64_t i = start;; ++i) {
      ASSERT_TRUE(same_design(cursor.design(), want[i])) << "start " << start << ", index " << i;
      if (i + 1 == grid.size()) break;
      cursor.advance();
    }
  }
}

TEST(GridCursor, CopiesSameAsLinksAtEveryStep) {
  const Study study = study_from(kChain);
  const Grid grid(study);
  GridCursor cursor(grid, 0);
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const Design& d = cursor.design();
    EXPECT_EQ(d.rear_wheel_diameter_in, d.front_wheel_diameter_in) << "index " << i;
    EXPECT_EQ(d.rear_pulley_teeth, d.rear_motor_pulley_teeth) << "index " << i;
    EXPECT_EQ(d.front_pulley_teeth, d.rear_motor_pulley_teeth) << "index " << i;
    EXPECT_TRUE(same_design(d, grid.design_at(i))) << "index " << i;
    if (i + 1 < grid.size()) cursor.advance();
  }
}

}  // namespace
}  // namespace drivesweep
