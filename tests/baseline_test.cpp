// Tests of a study's "baseline" in a grid run: its rank among all feasible designs against a
// plain brute force written here (every design of the grid in nested loops of its own, judged by
// the spec's formulas with the metrics of compute_metrics, sorted by the documented order: the
// objective at 40 significant bits, then the wheel-speed mismatch in units of 1e-9 %, then grid
// order; a baseline that is not a grid design after the grid designs it ties with), for a
// baseline on the grid, one off it, and infeasible ones, with 1 and 2 jobs, pruned or not.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/json_fingerprint.hpp"
#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/by_hand.hpp"

namespace drivesweep {
namespace {

// The grid every study below sweeps, in the order of its loops (current limit outermost, as
// the parameter table orders them), with the shipped sweep's motor pulleys and gearbox.
const std::vector<double> kCurrents{60, 80, 100};
const std::vector<double> kFrontPulleys{16, 18, 20, 22, 24};
const std::vector<double> kRearPulleys{22, 24, 26, 28, 30, 32};

struct Wheels {
  std::vector<double> front, rear;
};

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

std::string study_text(const Wheels& w, const std::string& baseline) {
  return R"({"name": "baseline_test", "parameters": {"gearbox_reduction": 19,
    "front_motor_pulley_teeth": 30, "rear_motor_pulley_teeth": 30,
    "current_limit_a": )" +
         list(kCurrents) + R"(, "front_wheel_diameter_in": )" + list(w.front) +
         R"(, "front_pulley_teeth": )" + list(kFrontPulleys) + R"(, "rear_wheel_diameter_in": )" +
         list(w.rear) + R"(, "rear_pulley_teeth": )" + list(kRearPulleys) + R"(},
    "simulation": {"method": "exact", "time_step_s": 0.02, "total_time_s": 5},
    "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5},
                    "wheel_speed_match": {"max_mismatch_percent": 0.5},
                    "limits": [{"metric": "traction_ratio", "min": 1.0}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
    "output": {"top": 3},
    "baseline": )" +
         baseline + "}";
}

Study load(const std::string& text) { return load_study(parse_json_text(text, "b.json")); }

// What the brute force finds for a design: feasible (the place it ranks at), or not.
struct Judged {
  bool feasible = false;
  double key = 0, secondary = 0;
};

Judged judge_by_hand(const Study& s, const Design& d) {
  const double rise = (d.rear_wheel_diameter_in - d.front_wheel_diameter_in) / 2;
  if (!(std::fabs(rise - 0.5) <= 1e-9)) return {};
  const double kf = test::k_front_by_hand(d), kr = test::k_rear_by_hand(d);
  const double mismatch = 100 * std::fabs(kf - kr) / kf;
  if (!(mismatch <= 0.5)) return {};
  const Metrics m = compute_metrics(d, s.simulation, 16 * 0.3048);
  if (!(m[Metric::traction_ratio] >= 1.0)) return {};
  const double t = m[Metric::time_to_distance_s];
  if (!std::isfinite(t)) return {};
  return {true, test::rounded_to_40_bits(t), std::nearbyint(mismatch / 1e-9)};
}

struct Expected {
  std::uint64_t feasible = 0;
  std::optional<std::uint64_t> baseline_index;
  std::uint64_t ahead = 0;  // feasible designs before the baseline
  std::uint64_t ties = 0;   // feasible grid designs that tie with it on both objectives
};

Expected brute_force(const Study& s, const Wheels& w, const Design& baseline) {
  const Judged b = judge_by_hand(s, baseline);
  Expected e;
  std::vector<std::tuple<double, double, std::uint64_t>> ranked;
  std::uint64_t index = 0;
  for (double a : kCurrents)
    for (double fw : w.front)
      for (double fp : kFrontPulleys)
        for (double rw : w.rear)
          for (double rp : kRearPulleys) {
            Design d = s.base;
            d.current_limit_a = a;
            d.front_wheel_diameter_in = fw;
            d.front_pulley_teeth = fp;
            d.rear_wheel_diameter_in = rw;
            d.rear_pulley_teeth = rp;
            const Judged j = judge_by_hand(s, d);
            if (j.feasible) ranked.emplace_back(j.key, j.secondary, index);
            if (a == baseline.current_limit_a && fw == baseline.front_wheel_diameter_in &&
                fp == baseline.front_pulley_teeth && rw == baseline.rear_wheel_diameter_in &&
                rp == baseline.rear_pulley_teeth) {
              e.baseline_index = index;
            }
            ++index;
          }
  std::sort(ranked.begin(), ranked.end());
  e.feasible = ranked.size();
  const std::tuple<double, double, std::uint64_t> place{
      b.key, b.secondary, e.baseline_index.value_or(std::numeric_limits<std::uint64_t>::max())};
  e.ahead = static_cast<std::uint64_t>(std::lower_bound(ranked.begin(), ranked.end(), place) -
                                       ranked.begin());
  e.ties =
      static_cast<std::uint64_t>(std::count_if(ranked.begin(), ranked.end(), [&](const auto& r) {
        return std::get<0>(r) == b.key && std::get<1>(r) == b.secondary;
      }));
  return e;
}

// The spec's design: 2.5 / 3.5 in wheels, 20 / 28 teeth, 80 A.
constexpr const char* kSpecDesign =
    R"({"current_limit_a": 80, "front_wheel_diameter_in": 2.5, "front_pulley_teeth": 20,
        "rear_wheel_diameter_in": 3.5, "rear_pulley_teeth": 28})";
const Wheels kWithSpecWheels{{2.5, 3, 3.5}, {3.5, 4, 4.5}};
const Wheels kWithoutSpecWheels{{2.75, 3, 3.25, 3.5}, {3.25, 3.5, 3.75, 4, 4.5}};

// `min_ties`: the grid designs at least that tie with the baseline on both objectives, so that
// the case covers grid order (or, off the grid, the place after the ties).
void expect_rank_as_brute_force(const Wheels& w, const std::string& baseline, bool on_grid,
                                std::uint64_t min_ties) {
  const Study s = load(study_text(w, baseline));
  ASSERT_TRUE(s.baseline);
  const Expected want = brute_force(s, w, s.baseline->design);
  EXPECT_EQ(want.baseline_index.has_value(), on_grid);
  EXPECT_GT(want.feasible, 2 * s.top);  // the rank counts beyond the designs kept
  EXPECT_GT(want.ahead, s.top);
  EXPECT_GE(want.ties, min_ties);
  for (unsigned jobs : {1u, 2u}) {
    for (bool prune : {true, false}) {
      SCOPED_TRACE("jobs " + std::to_string(jobs) + (prune ? ", pruned" : ", every design"));
      SweepOptions o;
      o.jobs = jobs;
      o.top = s.top;
      o.prune = prune;
      const SweepResult r = run_sweep(s, o);
      ASSERT_TRUE(r.baseline);
      EXPECT_EQ(r.counts.feasible, want.feasible);
      EXPECT_TRUE(r.baseline->feasible());
      EXPECT_EQ(r.baseline->grid_index, want.baseline_index);
      ASSERT_TRUE(r.baseline->ahead);
      EXPECT_EQ(*r.baseline->ahead, want.ahead);
    }
  }
}

TEST(Baseline, OnTheGridRanksWhereTheBruteForceRanksIt) {
  expect_rank_as_brute_force(kWithSpecWheels, kSpecDesign, true, 2);
}

TEST(Baseline, OffTheGridRanksAfterTheGridDesignsItTies) {
  // 3 / 24 and 4 / 32 give the spec design's K_sys: grid designs that tie with it rank first.
  expect_rank_as_brute_force(kWithoutSpecWheels, kSpecDesign, false, 1);
}

TEST(Baseline, OffTheGridCurrentLimitRanksBetweenGridDesigns) {
  expect_rank_as_brute_force(kWithSpecWheels,
                             R"({"current_limit_a": 90, "front_wheel_diameter_in": 3,
                                 "front_pulley_teeth": 24, "rear_wheel_diameter_in": 4,
                                 "rear_pulley_teeth": 32})",
                             false, 0);
}

// An infeasible baseline: the first constraint it fails, its metrics computed anyway, no rank.
void expect_rejected(const std::string& baseline, Verdict verdict) {
  const Study s = load(study_text(kWithSpecWheels, baseline));
  ASSERT_TRUE(s.baseline);
  EXPECT_FALSE(judge_by_hand(s, s.baseline->design).feasible);
  const Metrics m = compute_metrics(s.baseline->design, s.simulation, 16 * 0.3048);
  for (bool prune : {true, false}) {
    SweepOptions o;
    o.jobs = 2;
    o.prune = prune;
    const SweepResult r = run_sweep(s, o);
    ASSERT_TRUE(r.baseline);
    EXPECT_EQ(r.baseline->evaluation.verdict, verdict);
    EXPECT_FALSE(r.baseline->ahead);
    EXPECT_EQ(r.baseline->evaluation.metrics[Metric::time_to_distance_s],
              m[Metric::time_to_distance_s]);
  }
}

TEST(Baseline, NotLevelFailsTheRideHeightWithItsMetricsShown) {
  expect_rejected(R"({"front_wheel_diameter_in": 2.5, "rear_wheel_diameter_in": 3.25})",
                  Verdict::ride_height);
}

TEST(Baseline, OutOfSyncFailsTheWheelSpeedMatch) {
  expect_rejected(R"({"front_wheel_diameter_in": 2.5, "front_pulley_teeth": 20,
                      "rear_wheel_diameter_in": 3.5, "rear_pulley_teeth": 24})",
                  Verdict::wheel_speed_match);
}

TEST(Baseline, UnableToBreakTractionFailsTheLimit) {
  // 10 A: stall torque well below the traction limit (traction_ratio < 1).
  expect_rejected(R"({"current_limit_a": 10, "front_wheel_diameter_in": 2.5,
                      "front_pulley_teeth": 20, "rear_wheel_diameter_in": 3.5,
                      "rear_pulley_teeth": 28})",
                  Verdict::limits);
}

TEST(Baseline, ParametersItDoesNotNameTakeTheStudysFixedValues) {
  const Study s = load(study_text(kWithSpecWheels, R"({"current_limit_a": 70})"));
  ASSERT_TRUE(s.baseline);
  EXPECT_EQ(s.baseline->design.current_limit_a, 70);
  EXPECT_EQ(s.baseline->design.gearbox_reduction, 19);         // the study's scalar
  EXPECT_EQ(s.baseline->design.front_motor_pulley_teeth, 30);  // likewise
  EXPECT_EQ(s.baseline->design.total_weight_lb, 30);           // Table 5
}

// A study whose baseline is a design file, written with the file into a fresh folder.
Study load_with_baseline_file(const std::string& design_text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "drivesweep-baseline-hash-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "current.json") << design_text;
  const std::string text = study_text(kWithSpecWheels, R"("current.json")");
  std::ofstream(dir / "study.json") << text;
  Study s = load_study(read_json_file((dir / "study.json").string()));
  std::filesystem::remove_all(dir);
  return s;
}

TEST(Baseline, TheStudyHashCoversTheBaselineFilesDesign) {
  const Study a = load_with_baseline_file(R"({"parameters": {"current_limit_a": 70}})");
  const Study b = load_with_baseline_file(R"({"parameters": {"current_limit_a": 80}})");
  ASSERT_TRUE(a.baseline && b.baseline);
  EXPECT_EQ(a.baseline->design.current_limit_a, 70);
  EXPECT_NE(a.hash, b.hash);  // the same study text, another baseline design
  // A study without a baseline file keeps the hash of its own document alone.
  const std::string inline_text = study_text(kWithSpecWheels, R"({"current_limit_a": 70})");
  EXPECT_EQ(load(inline_text).hash, json_fingerprint(nlohmann::json::parse(inline_text)));
}

}  // namespace
}  // namespace drivesweep
