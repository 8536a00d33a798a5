#pragma once
// Closeness of doubles, with messages that show both values to the last digit.

#include <gtest/gtest.h>

namespace drivesweep::test {

// |got - want| / |want|: the relative error of got.
[[nodiscard]] double relative_error(double got, double want);

// |got - want| <= tol |want|; on failure both values to 17 digits and the relative error.
[[nodiscard]] ::testing::AssertionResult near_rel(double got, double want, double tol);

}  // namespace drivesweep::test
