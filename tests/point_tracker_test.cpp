// Tests of PointTracker (src/search/point_tracker.cpp): which of the points offered it keeps as
// the best feasible one and, while there is none, as the closest infeasible one. The points are
// made up here; the expected choices follow from their values by inspection.

#include "drivesweep/search/point_tracker.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/study_text.hpp"

namespace drivesweep {
namespace {

Study top_speed_study() {
  return test::study_from(test::StudyText{.parameters = R"("gearbox_reduction": [12, 15])",
                                          .objective = R"("maximize": "top_speed_mph")",
                                          .search = R"("method": "nlopt")"});
}

// A design told apart by its gearbox reduction.
Design design(double gearbox_reduction) {
  Design d;
  d.gearbox_reduction = gearbox_reduction;
  return d;
}

struct Tracked {
  Study study = top_speed_study();
  Evaluator evaluator{study};
  std::vector<ProblemConstraint> constraints{{Verdict::limits, 0, false, "first"},
                                             {Verdict::limits, 1, true, "second"}};
  PointTracker points{study, evaluator, constraints};
  int metrics_asked = 0;

  void offer(double gearbox, bool feasible, double objective, std::vector<double> g) {
    points.offer(
        design(gearbox), feasible, objective, 0.0, g,
        [this] {
          ++metrics_asked;
          return Metrics{};
        },
        [gearbox](std::size_t i) { return gearbox * 10 + static_cast<double>(i); });
  }
};

TEST(PointTracker, KeepsTheLargestObjectiveOfAMaximisedStudyAndTheFirstOfATie) {
  Tracked t;
  t.offer(12, true, 20.0, {-1, -1});
  t.offer(13, true, 25.0, {-1, -1});
  t.offer(14, true, 25.0, {-1, -1});  // a tie: the first point found stays
  t.offer(15, true, 22.0, {-1, -1});
  ASSERT_TRUE(t.points.best());
  EXPECT_EQ(t.points.best()->design.gearbox_reduction, 13);
  EXPECT_EQ(t.points.best()->objective, 25.0);
  EXPECT_EQ(t.metrics_asked, 2);  // the metrics of the two points kept, no others
}

TEST(PointTracker, KeepsTheInfeasiblePointWithTheLeastGreatestViolation) {
  Tracked t;
  t.offer(12, false, 0, {0.5, 0.2});  // worst 0.5, by the first constraint
  t.offer(13, false, 0, {0.1, 0.3});  // worst 0.3, by the second: closer
  t.offer(14, false, 0, {0.3, 0.0});  // worst 0.3 again: not closer, not kept
  EXPECT_FALSE(t.points.best());
  ASSERT_TRUE(t.points.closest());
  EXPECT_EQ(t.points.closest()->closest.gearbox_reduction, 13);
  EXPECT_EQ(t.points.closest()->description, "second");
  EXPECT_EQ(t.points.closest()->limit, 1u);
  EXPECT_EQ(t.points.closest()->reached, 131.0);  // reached(1) at gearbox 13
  EXPECT_TRUE(t.points.closest()->has_point);
}

TEST(PointTracker, APointMeetingEveryConstraintButInfeasibleIsUnreachable) {
  Tracked t;
  t.offer(12, false, 0, {0.5, 0.2});
  t.offer(13, false, 0, {-0.1, 0.0});
  ASSERT_TRUE(t.points.closest());
  EXPECT_EQ(t.points.closest()->verdict, Verdict::unreachable);
  EXPECT_EQ(t.points.closest()->closest.gearbox_reduction, 13);
}

TEST(PointTracker, OnceAPointIsFeasibleTheClosestIsNoLongerUpdated) {
  Tracked t;
  t.offer(12, false, 0, {0.5, 0.2});
  t.offer(13, true, 20.0, {-1, -1});
  t.offer(14, false, 0, {0.1, 0.0});  // closer, but a feasible point is known
  ASSERT_TRUE(t.points.closest());
  EXPECT_EQ(t.points.closest()->closest.gearbox_reduction, 12);
  EXPECT_EQ(t.metrics_asked, 2);
}

}  // namespace
}  // namespace drivesweep
