#include <gtest/gtest.h>

#include "drivesweep/model/metrics.hpp"

TEST(Smoke, DefaultDesignHasFiniteTopSpeed) {
  const auto m = drivesweep::compute_metrics({}, {}, 16 * 0.3048);
  EXPECT_GT(m[drivesweep::Metric::top_speed_mph], 15.0);
}
