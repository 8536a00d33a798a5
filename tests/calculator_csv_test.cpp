// The calculator's CSV (src/report/calculator_csv.cpp) against the spec's Euler loop written out
// independently (tests/data/reference/default-design-euler-dt0.02.csv, speed in m/s).

#include "drivesweep/report/calculator_csv.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "support/near.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string csv_of(CsvLayout layout) {
  SimulationSettings s;
  s.method = Method::euler;  // the reference's loop, dt 0.02 s over 5 s
  std::ostringstream out;
  write_calculator_csv(out, Design{}, s, layout);
  return out.str();
}

constexpr double kMetresPerSecondPerMph = 0.44704;

// The rows from `first` on, against the reference's: the same times, written as it writes
// them, and the same speed, acceleration, force, torque and status (to its 10 digits).
void expect_reference_rows(const std::vector<std::string>& lines, std::size_t first) {
  const std::vector<std::string> reference =
      lines_of(test::file_text(test::reference_path("default-design-euler-dt0.02.csv")));
  ASSERT_EQ(lines.size() - first, reference.size() - 1);  // the reference has a header
  for (std::size_t i = 1; i < reference.size(); ++i) {
    const std::vector<std::string> want = split(reference[i]);
    const std::vector<std::string> got = split(lines[first + i - 1]);
    ASSERT_EQ(got.size(), 7U) << lines[first + i - 1];
    EXPECT_EQ(got[0], want[0]) << "time of row " << i;
    EXPECT_TRUE(
        test::near_rel(std::stod(got[1]) * kMetresPerSecondPerMph, std::stod(want[1]), 1e-9))
        << "speed of row " << i;
    for (std::size_t k = 2; k <= 4; ++k) {
      EXPECT_TRUE(test::near_rel(std::stod(got[k]), std::stod(want[k]), 1e-9))
          << "column " << k << " of row " << i;
    }
    EXPECT_EQ(got[5], want[5]) << "status of row " << i;
  }
}

TEST(CalculatorCsv, KeepsTheCalculatorsLayoutByDefault) {
  const std::vector<std::string> lines = lines_of(csv_of(CsvLayout::calculator));
  ASSERT_GT(lines.size(), 23U);
  EXPECT_EQ(lines[0], "--- CONFIGURATION SPECS ---");
  EXPECT_EQ(lines[1], "Total Weight (lb),30");
  EXPECT_EQ(lines[21], "");
  EXPECT_EQ(lines[22], "Time(s),Speed(mph),Accel(g),Force(N),Torque(Nm),Status,Distance(m)");
  expect_reference_rows(lines, 23);
}

TEST(CalculatorCsv, PlainLayoutIsOneHeaderRowAndTheRows) {
  const std::vector<std::string> lines = lines_of(csv_of(CsvLayout::plain));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "time_s,speed_mph,accel_g,force_n,torque_nm,status,distance_m");
  expect_reference_rows(lines, 1);
}

TEST(CalculatorCsv, TimesAreWrittenToTheStepsDecimals) {
  // 0.02 accumulated three times is 0.06000000000000001 and 250 times 4.999999999999998; the
  // rows say 0.06 and 5.
  const std::vector<std::string> lines = lines_of(csv_of(CsvLayout::plain));
  ASSERT_EQ(lines.size(), 252U);
  EXPECT_EQ(split(lines[4])[0], "0.06");
  EXPECT_EQ(split(lines[251])[0], "5");
}

}  // namespace
}  // namespace drivesweep
