// Numbers as text: round-trip values for files, significant digits for tables, and "-" for a
// table cell that cannot be computed.

#include "drivesweep/io/number_format.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace drivesweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(NumberFormat, ValueIsTheShortestFormThatReadsBack) {
  EXPECT_EQ(format_value(0.1), "0.1");
  EXPECT_EQ(format_value(19.0), "19");
  EXPECT_EQ(format_value(1e-5), "1e-05");
  EXPECT_EQ(format_value(kNaN), "nan");
  EXPECT_EQ(format_value(-kInf), "-inf");
}

TEST(NumberFormat, SignificantKeepsTheGivenDigits) {
  EXPECT_EQ(format_significant(1.09983, 5), "1.0998");  // the spec design's 16 ft time
  EXPECT_EQ(format_significant(15.5127, 4), "15.51");
}

TEST(NumberFormat, AtStepRoundsToTheStepsDecimals) {
  EXPECT_EQ(format_at_step(0.02 + 0.02 + 0.02, 0.02), "0.06");  // 0.06000000000000001
  EXPECT_EQ(format_at_step(4.999999999999981, 0.02), "5");
  EXPECT_EQ(format_at_step(0.0, 0.02), "0");
  EXPECT_EQ(format_at_step(0.1, 0.02), "0.1");  // trailing zeros go
  EXPECT_EQ(format_at_step(0.0125000000000001, 0.0025), "0.0125");
  EXPECT_EQ(format_at_step(0.00003000000000000001, 1e-05), "0.00003");
  EXPECT_EQ(format_at_step(12.000000001, 1.0), "12");
  EXPECT_EQ(format_at_step(-0.0000001, 0.02), "0");  // never "-0"
}

TEST(NumberFormat, CellIsADashForWhatCannotBeComputed) {
  EXPECT_EQ(format_cell(kInf, 5), "-");
  EXPECT_EQ(format_cell(-kInf, 5), "-");
  EXPECT_EQ(format_cell(kNaN, 5), "-");
  EXPECT_EQ(format_cell(1.09983, 5), "1.0998");
  EXPECT_EQ(format_cell(0.0, 5), "0");
}

}  // namespace
}  // namespace drivesweep
