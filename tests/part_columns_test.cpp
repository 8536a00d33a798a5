// The part columns: results.csv, results.json and the ranked table name the part each design
// takes, in a column per part kind. Two parts of the same values but different masses are told
// apart by the grid index: each design's mass, added up by hand from the part its column names,
// is the model's total_weight_lb.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "drivesweep/report/part_columns.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

constexpr const char* kStudy = R"({
  "parts": {
    "motor": [{"name": "Repeat 1400", "parameters": {"motor_kv_rpm_per_volt": 1400}, "mass_g": 200},
              {"name": "Clone 1400", "parameters": {"motor_kv_rpm_per_volt": 1400}, "mass_g": 260},
              {"name": "BadAss, \"1130\"", "parameters": {"motor_kv_rpm_per_volt": 1130}, "mass_g": 190}],
    "front_wheel": [{"name": "w25", "parameters": {"front_wheel_diameter_in": 2.5}, "mass_g": 60},
                    {"name": "w30", "parameters": {"front_wheel_diameter_in": 3}, "mass_g": 90}]
  },
  "parameters": {
    "motor": "all", "front_wheel": "all",
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_wheel_diameter_in": [3, 3.5]
  },
  "constraints": {
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 2},
    "weight": {"base_lb": 27, "max_lb": 30}
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "output": {"top": 1000}
})";

struct HandPart {
  double value, mass_g;
};
const std::map<std::string, HandPart> kMotors{
    {"Repeat 1400", {1400, 200}}, {"Clone 1400", {1400, 260}}, {"BadAss, \"1130\"", {1130, 190}}};
const std::map<std::string, HandPart> kWheels{{"w25", {2.5, 60}}, {"w30", {3, 90}}};

TEST(PartColumns, EachDesignNamesThePartItTakes) {
  const Study study = test::study_from(kStudy);
  const SweepResult r = test::sweep(study, true);
  ASSERT_GT(r.candidates.size(), 10u);
  ASSERT_LT(r.candidates.size(), 1000u);  // the top holds every feasible design
  const PartColumns parts(study);
  const auto kinds = parts.kinds(false);
  ASSERT_EQ(kinds.size(), 2u);
  std::set<std::string> motors_seen;
  for (const Candidate& c : r.candidates) {
    const auto names = parts.names_at(kinds, c.grid_index);
    const HandPart& motor = kMotors.at(names[0]);
    const HandPart& wheel = kWheels.at(names[1]);
    EXPECT_EQ(c.design.motor_kv_rpm_per_volt, motor.value);
    EXPECT_EQ(c.design.front_wheel_diameter_in, wheel.value);
    // The base, two motors (one a side) and two front wheels, in pounds.
    const double hand_lb = 27.0 + (2 * motor.mass_g + 2 * wheel.mass_g) / 453.59237;
    EXPECT_NEAR(c.design.total_weight_lb, hand_lb, 1e-12) << names[0] << ", " << names[1];
    motors_seen.insert(names[0]);
  }
  EXPECT_EQ(motors_seen.size(), 3u);  // both 1400 rpm/V motors among them, told apart
}

TEST(PartColumns, TheResultFilesAndTheTableHaveAColumnPerKind) {
  const Study study = test::study_from(kStudy);
  const SweepResult r = test::sweep(study, true);
  ASSERT_FALSE(r.candidates.empty());
  const Candidate& best = r.candidates.front();
  const PartColumns parts(study);
  const auto names = parts.names_at(parts.kinds(false), best.grid_index);

  // results.csv: after the rank, a field per kind (a name with a comma or a quote quoted).
  std::istringstream csv(results_csv(study, r));
  std::string header, first_row;
  std::getline(csv, header);
  std::getline(csv, first_row);
  EXPECT_TRUE(header.starts_with("rank,motor,front_wheel,total_weight_lb,")) << header;
  auto quoted = [](const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
  };
  EXPECT_TRUE(first_row.starts_with("1," + quoted(names[0]) + "," + quoted(names[1]) + ","))
      << first_row;
  EXPECT_EQ(quoted("BadAss, \"1130\""), "\"BadAss, \"\"1130\"\"\"");

  // results.json: "parts" by kind.
  const auto j = results_json_object(study, r, DesignReview{});
  EXPECT_EQ(j["candidates"][0]["parts"]["motor"], names[0]);
  EXPECT_EQ(j["candidates"][0]["parts"]["front_wheel"], names[1]);

  // The ranked table (console and report.md): the kinds that vary after the rank, and the
  // robot's mass among the parameters under a weight budget.
  const TextTable t = ranked_table(study, r, 1);
  ASSERT_GE(t.headers.size(), 3u);
  EXPECT_EQ(t.headers[1], "motor");
  EXPECT_EQ(t.headers[2], "front_wheel");
  EXPECT_NE(std::ranges::find(t.headers, "weight lb"), t.headers.end());
  EXPECT_EQ(t.rows[0][1], names[0]);
}

// A study without parts has no part column: its files keep the columns they had.
TEST(PartColumns, AStudyWithoutPartsHasNone) {
  const Study study = test::study_from(R"({"parameters": {"front_pulley_teeth": [18, 20]},
      "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  EXPECT_TRUE(PartColumns(study).kinds(false).empty());
  const SweepResult r = test::sweep(study, true);
  EXPECT_TRUE(results_csv(study, r).starts_with("rank,total_weight_lb,"));
}

}  // namespace
}  // namespace drivesweep
