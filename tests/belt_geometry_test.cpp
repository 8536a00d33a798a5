// The open-belt geometry (src/model/belt_geometry.*): the closed-form length against a hand
// calculation and against the perimeter of the two pulleys' convex hull measured numerically
// (which is what a belt wrapped tight round them is), and the centre distance solved back.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "drivesweep/model/belt_geometry.hpp"
#include "support/near.hpp"

namespace drivesweep {
namespace {

using test::near_rel;

struct Point {
  double x, y;
};

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The perimeter of the convex hull of two circles, radius R at (0, 0) and r at (C, 0), each
// sampled at n points (Andrew's monotone chain). An inscribed polygon: short of the hull by a
// relative (2 pi / n)^2 / 24 or so.
double hull_perimeter(double big, double small, double c, int n) {
  std::vector<Point> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    p.push_back({big * std::cos(a), big * std::sin(a)});
    p.push_back({c + small * std::cos(a), small * std::sin(a)});
  }
  std::sort(p.begin(), p.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Point> hull(2 * p.size());
  std::size_t k = 0;
  for (const Point& q : p) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], q) <= 0) --k;
    hull[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  double perimeter = 0;
  for (std::size_t i = 0; i + 1 < k; ++i) {
    perimeter += std::hypot(hull[i + 1].x - hull[i].x, hull[i + 1].y - hull[i].y);
  }
  return perimeter;
}

TEST(BeltGeometry, PitchRadiusIsTeethTimesPitchOverTwoPi) {
  // 20 teeth of 5 mm: a 100 mm pitch circle, radius 100 / (2 pi) = 15.915494309189533 mm.
  EXPECT_TRUE(near_rel(pulley_pitch_radius(20, 5.0), 15.915494309189533, 1e-15));
}

TEST(BeltGeometry, LengthMatchesTheClosedFormByHand) {
  // R = 2, r = 1, C = 5: 2 sqrt(25 - 1) = 9.797958971132712, pi (2 + 1) = 9.42477796076938,
  // 2 (2 - 1) asin(1 / 5) = 0.4027158415806616; the sum 19.625452773482753.
  EXPECT_TRUE(near_rel(open_belt_length(2, 1, 5), 19.625452773482753, 1e-15));
  EXPECT_TRUE(near_rel(open_belt_length(1, 2, 5), 19.625452773482753, 1e-15));  // symmetric
  // Equal pulleys: two straight runs of C and two half wraps, 2 C + 2 pi R.
  EXPECT_TRUE(near_rel(open_belt_length(1.5, 1.5, 4), 8.0 + 3.0 * std::numbers::pi, 1e-15));
}

TEST(BeltGeometry, LengthIsTheTightHullOfBothPulleys) {
  const std::pair<double, double> pulleys[] = {{2, 1}, {1.2, 1.2}, {3.1, 0.4}, {0.75, 0.5}};
  for (const auto& [big, small] : pulleys) {
    for (const double c : {big + small + 0.01, 2.0 * (big + small), 10.0}) {
      const double numeric = hull_perimeter(big, small, c, 10000);
      EXPECT_TRUE(near_rel(open_belt_length(big, small, c), numeric, 1e-7))
          << "R " << big << ", r " << small << ", C " << c;
    }
  }
}

TEST(BeltGeometry, CentreDistanceSolvesBackToTheGeometry) {
  // HTD 5 mm pulleys in inches, at chassis-like centre distances.
  const double pitch = 5.0 / 25.4;
  for (const double big_teeth : {20.0, 28.0, 36.0, 60.0}) {
    for (const double small_teeth : {12.0, 18.0, 20.0}) {
      const double big = pulley_pitch_radius(big_teeth, pitch);
      const double small = pulley_pitch_radius(small_teeth, pitch);
      for (const double c : {big + small + 1e-3, 2.5, 4.0, 7.25, 30.0}) {
        if (!(c > big + small)) continue;
        const double length = open_belt_length(big, small, c);
        EXPECT_NEAR(open_belt_center_distance(big, small, length), c, 1e-9)
            << big_teeth << " and " << small_teeth << " teeth";
        EXPECT_NEAR(open_belt_center_distance(small, big, length), c, 1e-9);
      }
    }
  }
}

TEST(BeltGeometry, NoCentreDistanceForABeltTooShortToClearThePulleys) {
  // At C = R + r the pulleys touch: a belt no longer than that has no centre distance.
  const double touching = open_belt_length(2, 1, 3);
  EXPECT_TRUE(std::isnan(open_belt_center_distance(2, 1, touching)));
  EXPECT_TRUE(std::isnan(open_belt_center_distance(2, 1, touching - 0.5)));
  EXPECT_GT(open_belt_center_distance(2, 1, touching + 1e-6), 3.0);
}

}  // namespace
}  // namespace drivesweep
