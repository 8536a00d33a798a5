// The fit's log reader on the formats docs/fitting.md names ("How to log a sprint") and on the
// calculator's own CSVs; its bad input is tests/fit_cli_tests.cmake's table.

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "drivesweep/fit/fit_log.hpp"
#include "drivesweep/report/calculator_csv.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

FitLog parse(const std::string& text, LogReadOptions options = {}) {
  return parse_fit_log(text, "log.csv", options);
}

TEST(FitLog, ReadsTimeInMillisecondsAndSpeedInMphIntoSeconds) {
  const FitLog log = parse("time_ms,speed_mph\n0,0\n10,1\n25,2.5\n");
  ASSERT_EQ(log.time_s.size(), 3U);
  EXPECT_DOUBLE_EQ(log.time_s[1], 0.010);
  EXPECT_DOUBLE_EQ(log.time_s[2], 0.025);  // irregular sampling is kept as logged
  ASSERT_EQ(log.channels.size(), 1U);
  EXPECT_EQ(log.motion().column, "speed_mph");
  EXPECT_EQ(log.motion().quantity, LoggedQuantity::speed);
  EXPECT_DOUBLE_EQ(log.motion().si_per_unit, 0.44704);  // 1 mph, exactly
  EXPECT_DOUBLE_EQ(log.motion().values[2], 2.5);        // kept in the logged unit
}

TEST(FitLog, SkipsEmptyCellsAndRowsWithoutTimeCountingThem) {
  const FitLog log =
      parse("time_s,distance_ft,battery_voltage_v\n0,0,22\n0.1,,21.5\n,3,20\n0.3,4\n");
  ASSERT_EQ(log.time_s.size(), 3U);  // the row with no time is left out
  EXPECT_EQ(log.skipped_cells, 3U);  // distance at 0.1, that row, voltage at 0.3
  EXPECT_TRUE(std::isnan(log.motion().values[1]));
  EXPECT_TRUE(std::isnan(log.channels[1].values[2]));
  EXPECT_EQ(log.motion_samples(), 2U);
  EXPECT_DOUBLE_EQ(log.motion().si_per_unit, 0.3048);
}

TEST(FitLog, ElectricalRpmBecomesMotorRadiansPerSecondThroughThePolePairs) {
  const FitLog log = parse("time_s,motor_erpm\n0,0\n0.1,60000\n", {6.0});
  // 60000 erpm / 6 pole pairs = 10000 rpm = 10000 * 2 pi / 60 rad/s.
  EXPECT_NEAR(log.motion().values[1] * log.motion().si_per_unit, 10000.0 * 2.0 * M_PI / 60.0, 1e-9);
  EXPECT_EQ(log.motion().quantity, LoggedQuantity::motor_speed);
}

TEST(FitLog, TheMotionColumnComesFirstAndOtherColumnsAreNamedAsIgnored) {
  const FitLog log = parse(
      "phase_current_a,time_s,status,battery_current_a,speed_m_s\n80,0,LIMIT,20,0\n75,0.1,MOTOR,"
      "19,1\n");
  ASSERT_EQ(log.channels.size(), 3U);
  EXPECT_EQ(log.channels[0].column, "speed_m_s");
  EXPECT_EQ(log.channels[1].quantity, LoggedQuantity::phase_current);
  EXPECT_EQ(log.channels[2].quantity, LoggedQuantity::battery_current);
  ASSERT_EQ(log.ignored_columns.size(), 1U);
  EXPECT_EQ(log.ignored_columns[0], "status");
}

TEST(FitLog, ReadsTheSpecCalculatorsOwnCsv) {
  const FitLog log = read_fit_log(test::reference_path("default-design-euler-dt0.02.csv"), {});
  EXPECT_EQ(log.time_s.size(), 251U);  // 0 to 5 s in steps of 0.02
  EXPECT_EQ(log.motion().column, "speed_m_per_s");
  EXPECT_DOUBLE_EQ(log.motion().values[1], 0.196133);  // its second row
  EXPECT_EQ(log.skipped_cells, 0U);
}

TEST(FitLog, ReadsSimulatesCsvPastItsConfigurationBlockWithThePhysicalModelsCurrents) {
  Design d;
  d.motor_resistance_ohm = 0.035;
  SimulationSettings s;
  s.model = DriveModel::physical;
  std::ostringstream csv;
  write_calculator_csv(csv, d, s);
  const FitLog log = parse(csv.str());
  EXPECT_EQ(log.time_s.size(), 251U);
  EXPECT_EQ(log.motion().column, "Speed(mph)");
  ASSERT_EQ(log.channels.size(), 4U);
  EXPECT_EQ(log.channels[1].column, "PhaseCurrent(A)");
  EXPECT_EQ(log.channels[2].quantity, LoggedQuantity::battery_current);
  EXPECT_EQ(log.channels[3].quantity, LoggedQuantity::battery_voltage);
}

}  // namespace
}  // namespace drivesweep
