// Part lists as sweep axes and the weight budget: a part-list study gives the results of the same
// study written with plain parameters, and the designs a weight budget rejects are counted by the
// pruned plan and by the plain enumeration (--no-prune) alike, checked against a nested-loop
// brute force written here that adds up each design's mass by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

constexpr const char* kQuestion = R"(
  "constraints": {
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 2},
    "limits": [{"metric": "traction_ratio", "min": 1.0}]
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "output": {"top": 400})";

// `csv` without its columns [first, first + count) (no field of it holds a comma).
std::string without_columns(const std::string& csv, std::size_t first, std::size_t count) {
  std::istringstream in(csv);
  std::string out, line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream fields_in(line);
    for (std::string f; std::getline(fields_in, f, ',');) fields.push_back(f);
    if (line.ends_with(',')) fields.emplace_back();
    fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(first),
                 fields.begin() + static_cast<std::ptrdiff_t>(first + count));
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i == 0 ? "" : ",") + fields[i];
    out += '\n';
  }
  return out;
}

// Parts of one parameter each, listed in an order of their own: the study that names them gives
// the same file as the one that lists their values.
TEST(PartAxes, APartListStudyEqualsTheStudyWithPlainParameters) {
  const std::string parts = R"(
  "parts": {
    "gearbox": [{"name": "27:1", "parameters": {"gearbox_reduction": 27}},
                {"name": "19:1", "parameters": {"gearbox_reduction": 19}, "mass_g": 120},
                {"name": "12:1", "parameters": {"gearbox_reduction": 12}}],
    "motor": [{"name": "BadAss 3515 1130kv", "parameters": {"motor_kv_rpm_per_volt": 1130}},
              {"name": "Repeat 3536 1400kv", "parameters": {"motor_kv_rpm_per_volt": 1400}}],
    "front_wheel": [{"name": "2.5 in", "parameters": {"front_wheel_diameter_in": 2.5}},
                    {"name": "3 in", "parameters": {"front_wheel_diameter_in": 3}}]
  },)";
  const std::string rest = R"(
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_pulley_teeth": {"from": 12, "to": 40},
    "rear_wheel_diameter_in": [3, 3.5, 4],
    "current_limit_a": [60, 80]
  },)";
  const Study with_parts =
      test::study_from("{" + parts + R"("parameters": {"gearbox": ["19:1", "12:1", "27:1"],
        "motor": "all", "front_wheel": ["2.5 in", "3 in"],)" +
                       rest + kQuestion + "}");
  const Study plain =
      test::study_from(std::string(R"({"parameters": {"gearbox_reduction": [19, 12, 27],
        "motor_kv_rpm_per_volt": [1130, 1400], "front_wheel_diameter_in": [2.5, 3],)") +
                       rest + kQuestion + "}");
  const SweepResult a = test::sweep(with_parts, true);
  const SweepResult b = test::sweep(plain, true);
  ASSERT_GT(a.counts.feasible, 10u);
  EXPECT_EQ(a.counts.total, b.counts.total);
  // The part study's file has a column per kind after the rank (part_columns_test.cpp): without
  // them it is the plain study's.
  EXPECT_EQ(without_columns(results_csv(with_parts, a), 1, 3), results_csv(plain, b));
  EXPECT_EQ(results_csv(with_parts, a), results_csv(with_parts, test::sweep(with_parts, false)));
}

// A part that sets two parameters takes both together: the study equals the union of the
// studies that set each part's values as scalars.
TEST(PartAxes, APartSetsAllItsParametersTogether) {
  const std::string parts = R"(
  "parts": {"pulleys": [
    {"name": "20/30", "parameters": {"front_pulley_teeth": 20, "front_motor_pulley_teeth": 30}},
    {"name": "24/32", "parameters": {"front_pulley_teeth": 24, "front_motor_pulley_teeth": 32}},
    {"name": "16/30", "parameters": {"front_pulley_teeth": 16, "front_motor_pulley_teeth": 30}}]},)";
  const std::string rest = R"(
    "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
    "rear_pulley_teeth": {"from": 12, "to": 40},
    "front_wheel_diameter_in": {"from": 1.5, "to": 4, "step": 0.5},
    "rear_wheel_diameter_in": {"from": 2.5, "to": 4.5, "step": 0.5},
    "current_limit_a": [60, 80]
  },)";
  const Study study = test::study_from("{" + parts + R"("parameters": {"pulleys": "all",)" + rest +
                                       kQuestion + "}");
  const SweepResult all = test::sweep(study, true);
  std::uint64_t total = 0, feasible = 0;
  std::vector<Candidate> union_of_parts;
  for (const auto& [pulley, motor] : {std::pair{20, 30}, {24, 32}, {16, 30}}) {
    const Study one = test::study_from(
        R"({"parameters": {"front_pulley_teeth": )" + std::to_string(pulley) +
        R"(, "front_motor_pulley_teeth": )" + std::to_string(motor) + "," + rest + kQuestion + "}");
    const SweepResult r = test::sweep(one, true);
    total += r.counts.total;
    feasible += r.counts.feasible;
    union_of_parts.insert(union_of_parts.end(), r.candidates.begin(), r.candidates.end());
  }
  EXPECT_EQ(all.counts.total, total);
  EXPECT_EQ(all.counts.feasible, feasible);
  ASSERT_GT(feasible, 0u);
  ASSERT_EQ(all.candidates.size(), union_of_parts.size());  // top 400 holds them all
  // Every design of the part study is one of a single part's, with the same objective.
  for (const Candidate& c : all.candidates) {
    const auto same = std::ranges::find_if(union_of_parts, [&](const Candidate& u) {
      return u.design.front_pulley_teeth == c.design.front_pulley_teeth &&
             u.design.front_motor_pulley_teeth == c.design.front_motor_pulley_teeth &&
             u.design.rear_motor_pulley_teeth == c.design.rear_motor_pulley_teeth &&
             u.design.rear_pulley_teeth == c.design.rear_pulley_teeth &&
             u.design.front_wheel_diameter_in == c.design.front_wheel_diameter_in &&
             u.design.rear_wheel_diameter_in == c.design.rear_wheel_diameter_in &&
             u.design.current_limit_a == c.design.current_limit_a;
    });
    ASSERT_NE(same, union_of_parts.end());
    EXPECT_EQ(same->metrics[Metric::time_to_distance_s], c.metrics[Metric::time_to_distance_s]);
  }
  EXPECT_EQ(results_csv(study, all), results_csv(study, test::sweep(study, false)));
}

// --- the weight budget: pruned, --no-prune and the brute force ----------------------------------

struct TestPart {
  double value;
  double mass_g;
};
const std::vector<TestPart> kMotors{{1400, 180}, {1130, 240}, {1700, 150}};  // Kv
const std::vector<TestPart> kGearboxes{{19, 300}, {12, 220}};                // reduction
const std::vector<TestPart> kFrontWheels{{2.5, 60}, {3.0, 90}};              // diameter, in

constexpr const char* kWeightStudy = R"({
  "parts": {
    "motor": [{"name": "m1400", "parameters": {"motor_kv_rpm_per_volt": 1400}, "mass_g": 180},
              {"name": "m1130", "parameters": {"motor_kv_rpm_per_volt": 1130}, "mass_g": 240},
              {"name": "m1700", "parameters": {"motor_kv_rpm_per_volt": 1700}, "mass_g": 150}],
    "gearbox": [{"name": "g19", "parameters": {"gearbox_reduction": 19}, "mass_g": 300},
                {"name": "g12", "parameters": {"gearbox_reduction": 12}, "mass_g": 220}],
    "front_wheel": [{"name": "w25", "parameters": {"front_wheel_diameter_in": 2.5}, "mass_g": 60},
                    {"name": "w30", "parameters": {"front_wheel_diameter_in": 3}, "mass_g": 90}]
  },
  "parameters": {
    "motor": "all", "gearbox": "all", "front_wheel": "all",
    "front_pulley_teeth": {"from": 12, "to": 40, "step": 4},
    "rear_pulley_teeth": {"from": 12, "to": 40, "step": 2},
    "rear_wheel_diameter_in": [3, 3.5, 4],
    "current_limit_a": [20, 70]
  },
  "constraints": {
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5},
    "wheel_speed_match": {"max_mismatch_percent": 3},
    "weight": {"base_lb": 27.8, "max_lb": 30},
    "limits": [{"metric": "traction_ratio", "min": 1.0}]
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "output": {"top": 50}
})";

// The study's designs one by one, in nested loops, each judged here in the counts' order, its
// mass the base plus two motors a side times motors_per_side, two gearboxes and two front wheels.
Counts brute_force_counts(const Study& study) {
  Counts c = counts_for(study);
  for (const TestPart& motor : kMotors) {
    for (const TestPart& gearbox : kGearboxes) {
      for (const TestPart& wheel : kFrontWheels) {
        for (const double per_side : {1.0}) {  // the spec model's one motor a side
          for (double fp = 12; fp <= 40; fp += 4) {
            for (double rp = 12; rp <= 40; rp += 2) {
              for (const double rw : {3.0, 3.5, 4.0}) {
                for (const double current : {20.0, 70.0}) {
                  ++c.total;
                  const double fw = wheel.value;
                  if (std::fabs((rw - fw) / 2.0 - 0.5) > 1e-9) {
                    c.reject({Verdict::ride_height, 0});
                    continue;
                  }
                  // K = r_w / (G T_pulley / T_motor), eq. (14), both motor pulleys 30 teeth.
                  const double k_front = fw / 2.0 * 0.0254 / (gearbox.value * fp / 30.0);
                  const double k_rear = rw / 2.0 * 0.0254 / (gearbox.value * rp / 30.0);
                  if (100.0 * std::fabs(k_front - k_rear) / k_front > 3.0) {
                    c.reject({Verdict::wheel_speed_match, 0});
                    continue;
                  }
                  const double grams =
                      2.0 * per_side * motor.mass_g + 2.0 * gearbox.mass_g + 2.0 * wheel.mass_g;
                  const double weight_lb = 27.8 + grams / 453.59237;
                  if (weight_lb > 30.0) {
                    c.reject({Verdict::weight, 0});
                    continue;
                  }
                  Design d;
                  d.total_weight_lb = weight_lb;
                  d.motor_kv_rpm_per_volt = motor.value;
                  d.gearbox_reduction = gearbox.value;
                  d.front_wheel_diameter_in = fw;
                  d.front_pulley_teeth = fp;
                  d.rear_pulley_teeth = rp;
                  d.rear_wheel_diameter_in = rw;
                  d.current_limit_a = current;
                  test::count_traction_limited_design(study, d, c);
                }
              }
            }
          }
        }
      }
    }
  }
  return c;
}

TEST(WeightBudget, PrunedAndPlainCountTheBruteForcesRejections) {
  const Study study = test::study_from(kWeightStudy);
  const Counts want = brute_force_counts(study);
  // The budget tells the designs apart: it rejects some, and some pass every constraint.
  EXPECT_GT(want.rejected(Verdict::weight), 0u);
  EXPECT_GT(want.rejected(Verdict::limits), 0u);
  EXPECT_GT(want.feasible, 0u);
  const SweepResult plain = test::sweep(study, false);
  const SweepResult pruned = test::sweep(study, true);
  for (const SweepResult* r : {&plain, &pruned}) {
    EXPECT_EQ(r->counts.total, want.total);
    EXPECT_EQ(r->counts.feasible, want.feasible);
    for (const Verdict v : {Verdict::ride_height, Verdict::wheel_speed_match, Verdict::weight,
                            Verdict::limits, Verdict::unreachable}) {
      EXPECT_EQ(r->counts.rejected(v), want.rejected(v))
          << (r == &plain ? "plain " : "pruned ") << to_string(v);
    }
  }
  EXPECT_EQ(results_csv(study, plain), results_csv(study, pruned));
  EXPECT_EQ(results_csv(study, pruned), results_csv(study, test::sweep(study, true, 3)));
}

TEST(WeightBudget, RankedDesignsWeighTheirParts) {
  const Study study = test::study_from(kWeightStudy);
  const SweepResult r = test::sweep(study, true);
  ASSERT_FALSE(r.candidates.empty());
  for (const Candidate& c : r.candidates) {
    const Design& d = c.design;
    double grams = 0;
    for (const TestPart& m : kMotors) grams += m.value == d.motor_kv_rpm_per_volt ? m.mass_g : 0;
    grams *= 2.0 * d.motors_per_side;
    for (const TestPart& g : kGearboxes) grams += g.value == d.gearbox_reduction ? 2 * g.mass_g : 0;
    for (const TestPart& w : kFrontWheels) {
      grams += w.value == d.front_wheel_diameter_in ? 2 * w.mass_g : 0;
    }
    EXPECT_DOUBLE_EQ(d.total_weight_lb, 27.8 + grams / 453.59237);
    EXPECT_LE(d.total_weight_lb, 30.0);
  }
}

}  // namespace
}  // namespace drivesweep
