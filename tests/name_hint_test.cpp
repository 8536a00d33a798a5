#include "drivesweep/io/name_hint.hpp"

#include <gtest/gtest.h>

namespace drivesweep {
namespace {

TEST(NameHint, AMisspeltNameGetsTheClosestOfItsKind) {
  EXPECT_EQ(unknown_name_hint("front_puley_teeth", NameKind::parameter),
            "; did you mean \"front_pulley_teeth\"? (see drivesweep list parameters)");
  EXPECT_EQ(unknown_name_hint("top_sped_mph", NameKind::metric),
            "; did you mean \"top_speed_mph\"? (see drivesweep list metrics)");
}

TEST(NameHint, AMetricWhereAParameterBelongsIsNamedAsAMetric) {
  EXPECT_EQ(unknown_name_hint("top_speed_mph", NameKind::parameter),
            "; \"top_speed_mph\" is a metric, not a parameter (see drivesweep list parameters)");
  EXPECT_EQ(unknown_name_hint("gearbox_reduction", NameKind::metric),
            "; \"gearbox_reduction\" is a parameter, not a metric (see drivesweep list metrics)");
}

TEST(NameHint, TheClosestNameMayBeOfTheOtherKind) {
  EXPECT_EQ(unknown_name_hint("top_sped_mph", NameKind::parameter),
            "; did you mean the metric \"top_speed_mph\"? (see drivesweep list parameters)");
  EXPECT_EQ(unknown_name_hint("gearbox_reduktion", NameKind::metric),
            "; did you mean the parameter \"gearbox_reduction\"? (see drivesweep list metrics)");
}

TEST(NameHint, NothingCloseStillPointsToTheList) {
  EXPECT_EQ(unknown_name_hint("zzzzzzzz", NameKind::parameter), "; see drivesweep list parameters");
  EXPECT_EQ(unknown_name_hint("zzzzzzzz", NameKind::metric), "; see drivesweep list metrics");
}

}  // namespace
}  // namespace drivesweep
