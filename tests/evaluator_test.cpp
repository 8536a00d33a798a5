// Tests of the Evaluator: each design gets the verdict of the first constraint it fails, in the
// order ride_height, wheel_speed_match, limits, unreachable (docs/study-format.md, "Constraints").
// Expected verdicts come from the spec's formulas written out here; metric values from
// compute_metrics.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "support/by_hand.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using test::k_front_by_hand;
using test::k_rear_by_hand;
using namespace test::spec_units;
using test::mismatch_percent_by_hand;
using test::rounded_to_40_bits;
using test::study_from;

std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The shipped sweep's constraints and objective.
const std::string kShearForceRules =
    test::shear_force_question("rules", R"("current_limit_a": [40, 80])").json();

// Two current limits ranked by top speed, under `constraints` (a JSON object's insides).
std::string top_speed_study(const std::string& constraints) {
  return test::StudyText{.name = "rules",
                         .parameters = R"("current_limit_a": [40, 80])",
                         .constraints = constraints,
                         .objective = R"("maximize": "top_speed_mph")"}
      .json();
}

TEST(Evaluator, VerdictNamesAreTheCountsNamesOfProductMd) {
  EXPECT_EQ(to_string(Verdict::feasible), "feasible");
  EXPECT_EQ(to_string(Verdict::ride_height), "ride_height");
  EXPECT_EQ(to_string(Verdict::wheel_speed_match), "wheel_speed_match");
  EXPECT_EQ(to_string(Verdict::limits), "limits");
  EXPECT_EQ(to_string(Verdict::unreachable), "unreachable");
}

// The constraints checked before any motion are the geometric ones; the limits and the
// objective need the metrics.
TEST(Evaluator, GeometricRejectionsAreRideHeightWheelSpeedMatchBeltAndWeight) {
  EXPECT_FALSE(fails_before_metrics(Verdict::feasible));
  EXPECT_TRUE(fails_before_metrics(Verdict::ride_height));
  EXPECT_TRUE(fails_before_metrics(Verdict::wheel_speed_match));
  EXPECT_TRUE(fails_before_metrics(Verdict::belt));
  EXPECT_TRUE(fails_before_metrics(Verdict::weight));
  EXPECT_FALSE(fails_before_metrics(Verdict::limits));
  EXPECT_FALSE(fails_before_metrics(Verdict::unreachable));
}

TEST(Evaluator, Table5DesignIsFeasibleWithItsMetricsAndObjective) {
  const Study study = study_from(kShearForceRules);
  const Evaluator evaluator(study);
  const Design d;  // 2.5/3.5 in wheels (0.5 in rise), 20/28 teeth (K_front = K_rear), 80 A
  const Evaluation e = evaluator.evaluate(d);
  EXPECT_EQ(e.verdict, Verdict::feasible);
  const Metrics want = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  for (std::size_t i = 0; i < kMetricCount; ++i) {
    if (std::isnan(want.values[i])) {
      EXPECT_TRUE(std::isnan(e.metrics.values[i])) << to_string(static_cast<Metric>(i));
    } else {
      EXPECT_EQ(e.metrics.values[i], want.values[i]) << to_string(static_cast<Metric>(i));
    }
  }
  EXPECT_EQ(e.objective, want[Metric::time_to_distance_s]);
  EXPECT_TRUE(std::isfinite(e.objective));
}

TEST(Evaluator, RideHeightIsCheckedFirstEvenWhenTheWheelsAreAlsoOutOfSync) {
  const Study study = study_from(kShearForceRules);
  const Evaluator evaluator(study);
  Design d;
  d.rear_wheel_diameter_in = 3.0;  // rise 0.25 in
  d.rear_pulley_teeth = 36;
  ASSERT_GT(mismatch_percent_by_hand(d), 0.5);
  EXPECT_FALSE(evaluator.meets_ride_height(d));
  EXPECT_FALSE(evaluator.meets_wheel_speed_match(d));
  EXPECT_EQ(evaluator.evaluate(d).verdict, Verdict::ride_height);
}

TEST(Evaluator, WheelSpeedMatchIsCheckedBeforeTheLimits) {
  const Study study = study_from(kShearForceRules);
  const Evaluator evaluator(study);
  Design d;
  d.rear_pulley_teeth = 30;  // K_rear 6.7 % below K_front
  d.current_limit_a = 10;    // and far below traction
  ASSERT_GT(mismatch_percent_by_hand(d), 0.5);
  EXPECT_TRUE(evaluator.meets_ride_height(d));
  EXPECT_FALSE(evaluator.meets_wheel_speed_match(d));
  EXPECT_EQ(evaluator.evaluate(d).verdict, Verdict::wheel_speed_match);
}

TEST(Evaluator, DesignBelowTheTractionRatioLimitIsRejectedByLimitsWithItsMetrics) {
  const Study study = study_from(kShearForceRules);
  const Evaluator evaluator(study);
  Design d;
  d.current_limit_a = 20;
  const Metrics want = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  ASSERT_LT(want[Metric::traction_ratio], 1.0);
  const Evaluation e = evaluator.evaluate(d);
  EXPECT_EQ(e.verdict, Verdict::limits);
  EXPECT_FALSE(evaluator.meets_limits(e.metrics));
  EXPECT_EQ(e.metrics[Metric::traction_ratio], want[Metric::traction_ratio]);
}

TEST(Evaluator, LimitsAreCheckedBeforeReachingTheDistance) {
  const Study study = study_from(R"({
    "name": "short-run",
    "parameters": {"current_limit_a": [20, 80]},
    "simulation": {"total_time_s": 0.5},
    "constraints": {"limits": [{"metric": "traction_ratio", "min": 1.0}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}
  })");
  const Evaluator evaluator(study);
  Design weak;
  weak.current_limit_a = 20;
  EXPECT_EQ(evaluator.evaluate(weak).verdict, Verdict::limits);
  // 16 ft in 0.5 s from rest would need about 4 g; mu = 1 allows about 1 g.
  const Evaluation e = evaluator.evaluate(Design{});
  EXPECT_EQ(e.verdict, Verdict::unreachable);
  EXPECT_TRUE(std::isinf(e.metrics[Metric::time_to_distance_s]));
}

TEST(Evaluator, RideHeightToleranceZeroMeansEqualUpToOneNanoinch) {
  const Study study = study_from(kShearForceRules);
  const Evaluator evaluator(study);
  Design d;
  d.rear_wheel_diameter_in = 3.5 + 1e-9;  // rise off by 5e-10 in
  EXPECT_TRUE(evaluator.meets_ride_height(d));
  d.rear_wheel_diameter_in = 3.5 - 1e-9;
  EXPECT_TRUE(evaluator.meets_ride_height(d));
  d.rear_wheel_diameter_in = 3.5 + 4e-9;  // off by 2e-9 in
  EXPECT_FALSE(evaluator.meets_ride_height(d));
  d.rear_wheel_diameter_in = 3.5 - 4e-9;
  EXPECT_FALSE(evaluator.meets_ride_height(d));
}

// A study whose one constraint is the ride height with this offset and tolerance.
Study ride_height_study(const std::string& offset_in, const std::string& tolerance_in) {
  return study_from(R"({"name": "tolerant", "parameters": {"current_limit_a": [40, 80]},
                        "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": )" +
                    offset_in + R"(, "tolerance_in": )" + tolerance_in + R"(}},
                        "objective": {"maximize": "top_speed_mph"}})");
}

TEST(Evaluator, RideHeightToleranceBoundsTheRiseError) {
  const Study study = ride_height_study("0.25", "0.01");
  const Evaluator evaluator(study);
  Design d;
  d.front_wheel_diameter_in = 3.0;
  for (double rear : {3.5, 3.481, 3.519}) {
    d.rear_wheel_diameter_in = rear;  // rise 0.25, 0.2405, 0.2595
    EXPECT_TRUE(evaluator.meets_ride_height(d)) << rear;
  }
  for (double rear : {3.479, 3.521, 3.0, 4.0}) {
    d.rear_wheel_diameter_in = rear;  // rise 0.2395, 0.2605, 0, 0.5
    EXPECT_FALSE(evaluator.meets_ride_height(d)) << rear;
    EXPECT_EQ(evaluator.evaluate(d).verdict, Verdict::ride_height) << rear;
  }
  // The bound is inclusive. With 0.125 in (all values exact in binary), front 3 in: rear 3.75
  // and 3.25 in (rise 0.375 and 0.125) are on it, 2^-8 in of diameter beyond is out.
  const Study wide_study = ride_height_study("0.25", "0.125");
  const Evaluator wide(wide_study);
  for (double rear : {3.75, 3.25}) {
    d.rear_wheel_diameter_in = rear;
    EXPECT_TRUE(wide.meets_ride_height(d)) << rear;
  }
  for (double rear : {3.7578125, 3.2421875}) {
    d.rear_wheel_diameter_in = rear;
    EXPECT_FALSE(wide.meets_ride_height(d)) << rear;
  }
}

TEST(Evaluator, MismatchPercentLimitIsInclusive) {
  Design d;
  d.rear_pulley_teeth = 29;
  const double mismatch = mismatch_percent_by_hand(d);
  ASSERT_GT(mismatch, 1.0);
  const auto rules = [](double max_percent) {
    return top_speed_study(R"("wheel_speed_match": {"max_mismatch_percent": )" +
                           exact(max_percent) + "}");
  };
  const Study at = study_from(rules(mismatch));
  EXPECT_TRUE(Evaluator(at).meets_wheel_speed_match(d));
  EXPECT_EQ(Evaluator(at).evaluate(d).verdict, Verdict::feasible);
  const Study below = study_from(rules(std::nextafter(mismatch, 0.0)));
  EXPECT_FALSE(Evaluator(below).meets_wheel_speed_match(d));
  EXPECT_EQ(Evaluator(below).evaluate(d).verdict, Verdict::wheel_speed_match);
}

TEST(Evaluator, KSysDifferenceCriterionComparesMetresPerRadian) {
  Design d;
  d.rear_pulley_teeth = 29;
  const double diff = std::fabs(k_front_by_hand(d) - k_rear_by_hand(d));
  ASSERT_GT(diff, 0.0);
  const auto rules = [](double max_diff) {
    return top_speed_study(R"("wheel_speed_match": {"max_k_sys_difference_m_per_rad": )" +
                           exact(max_diff) + "}");
  };
  EXPECT_TRUE(Evaluator(study_from(rules(diff))).meets_wheel_speed_match(d));
  EXPECT_FALSE(Evaluator(study_from(rules(std::nextafter(diff, 0.0)))).meets_wheel_speed_match(d));
  // The calculator's 1e-4 m/rad lets this 3.4 % mismatch (8.5e-5 m/rad) through.
  ASSERT_LT(diff, 1e-4);
  EXPECT_TRUE(Evaluator(study_from(rules(1e-4))).meets_wheel_speed_match(d));
  Design far = d;
  far.rear_pulley_teeth = 24;
  ASSERT_GT(std::fabs(k_front_by_hand(far) - k_rear_by_hand(far)), 1e-4);
  EXPECT_FALSE(Evaluator(study_from(rules(1e-4))).meets_wheel_speed_match(far));
}

// Evaluator::k_rear_window, the pruned sweep's and the buildable search's lookup window: every
// K_rear that the exact check accepts, scaled, lies in it, and it is no wider than the edges
// of the criterion (k_front (1 -+ p / 100), k_front -+ d) by more than its slack and round-off.
TEST(Evaluator, KRearWindowHoldsEveryKRearTheCheckAccepts) {
  const double k_front = 2.1718e-3;
  const double scale = 1.0 / 0.3717;  // a reciprocal, as the callers pass, with its round-off
  struct Case {
    const char* criterion;
    double lo_edge, hi_edge;  // the K_rear edges of the criterion, written out
  };
  for (const Case& c :
       {Case{R"("max_mismatch_percent": 0.5)", k_front * 0.995, k_front * 1.005},
        Case{R"("max_mismatch_percent": 0)", k_front, k_front},
        Case{R"("max_mismatch_percent": 150)", 0.0, k_front * 2.5},
        Case{R"("max_k_sys_difference_m_per_rad": 1e-4)", k_front - 1e-4, k_front + 1e-4}}) {
    SCOPED_TRACE(c.criterion);
    const Study study =
        study_from(top_speed_study(std::string(R"("wheel_speed_match": {)") + c.criterion + "}"));
    const Evaluator evaluator(study);
    const Evaluator::Window w = evaluator.k_rear_window(k_front, scale);
    EXPECT_LE(w.lo, c.lo_edge * scale);
    EXPECT_GE(w.lo, c.lo_edge * scale * (1 - 3e-9));
    EXPECT_GE(w.hi, c.hi_edge * scale);
    EXPECT_LE(w.hi, c.hi_edge * scale * (1 + 3e-9));
    // Around each edge, 200 neighbouring doubles: those the check accepts lie in the window,
    // even when the caller's own K_rear * scale is off by ten ulps either way (its ratio comes
    // from tooth counts, not from K_rear).
    constexpr double kCallerRoundOff = 10 * std::numeric_limits<double>::epsilon();
    std::size_t accepted = 0;
    for (const double edge : {c.lo_edge, c.hi_edge}) {
      double k = edge;
      for (int i = 0; i < 100; ++i) k = std::nextafter(k, 0.0);
      for (int i = 0; i < 200; ++i, k = std::nextafter(k, 1.0)) {
        if (k <= 0.0 || !evaluator.meets_wheel_speed_match(k_front, k)) continue;
        ++accepted;
        EXPECT_GE(k * scale * (1 - kCallerRoundOff), w.lo) << exact(k);
        EXPECT_LE(k * scale * (1 + kCallerRoundOff), w.hi) << exact(k);
      }
    }
    EXPECT_GT(accepted, 0u);
  }
  const Study none = study_from(top_speed_study(""));
  const Evaluator::Window all = Evaluator(none).k_rear_window(k_front, scale);
  EXPECT_EQ(all.lo, 0.0);
  EXPECT_EQ(all.hi, std::numeric_limits<double>::infinity());
}

TEST(Evaluator, MinAndMaxLimitsAreInclusiveBounds) {
  Design d;
  const Metrics m = compute_metrics(d, SimulationSettings{}, std::nullopt);
  const double stall = m[Metric::stall_torque_nm];
  const auto rules = [](const std::string& limit) {
    return top_speed_study(R"("limits": [)" + limit + "]");
  };
  const auto verdict = [&](const std::string& limit) {
    return Evaluator(study_from(rules(limit))).evaluate(d).verdict;
  };
  const std::string metric = R"("metric": "stall_torque_nm")";
  EXPECT_EQ(verdict("{" + metric + R"(, "min": )" + exact(stall) + "}"), Verdict::feasible);
  EXPECT_EQ(verdict("{" + metric + R"(, "max": )" + exact(stall) + "}"), Verdict::feasible);
  EXPECT_EQ(verdict("{" + metric + R"(, "min": )" + exact(std::nextafter(stall, 10.0)) + "}"),
            Verdict::limits);
  EXPECT_EQ(verdict("{" + metric + R"(, "max": )" + exact(std::nextafter(stall, 0.0)) + "}"),
            Verdict::limits);
  EXPECT_EQ(verdict("{" + metric + R"(, "min": 0.1, "max": 1})"), Verdict::feasible);
  // Every limit must hold: the second one fails.
  EXPECT_EQ(verdict("{" + metric + R"(, "min": 0.1}, {"metric": "top_speed_mph", "max": 10})"),
            Verdict::limits);
}

TEST(Evaluator, FirstFailingLimitIsTheIndexOfTheFirstLimitInStudyOrder) {
  const Design d;
  const Metrics m = compute_metrics(d, SimulationSettings{}, std::nullopt);
  // The Table 5 design: stall torque within [0.1, 1] N m, top speed above 10 mph.
  ASSERT_GE(m[Metric::stall_torque_nm], 0.1);
  ASSERT_LE(m[Metric::stall_torque_nm], 1.0);
  ASSERT_GT(m[Metric::top_speed_mph], 10.0);
  const auto with_limits = [](const std::string& limits) {
    return study_from(R"({"name": "l", "parameters": {"current_limit_a": [40, 80]},
                          "constraints": {"limits": [)" +
                      limits + R"(]}, "objective": {"maximize": "top_speed_mph"}})");
  };
  const std::string met = R"({"metric": "stall_torque_nm", "min": 0.1, "max": 1})";
  const std::string slow = R"({"metric": "top_speed_mph", "max": 10})";
  const std::string fast = R"({"metric": "top_speed_mph", "min": 10})";
  const Study second_fails = with_limits(met + ", " + slow + ", " + slow);
  EXPECT_EQ(Evaluator(second_fails).first_failing_limit(m), 1u);
  EXPECT_FALSE(Evaluator(second_fails).meets_limits(m));
  const Study first_fails = with_limits(slow + ", " + met);
  EXPECT_EQ(Evaluator(first_fails).first_failing_limit(m), 0u);
  const Study all_met = with_limits(met + ", " + fast);
  EXPECT_EQ(Evaluator(all_met).first_failing_limit(m), 2u);  // limits.size(): none fails
  EXPECT_TRUE(Evaluator(all_met).meets_limits(m));
}

TEST(Evaluator, LimitOnAMetricThatCannotBeComputedFails) {
  const Study study = study_from(R"({
    "name": "loads",
    "parameters": {"cog_from_rear_contact_in": 3, "cog_to_front_contact_in": 2},
    "constraints": {"limits": [{"metric": "front_normal_load_n", "min": 0}]},
    "objective": {"maximize": "top_speed_mph"}
  })");
  const Evaluator evaluator(study);
  Design with_cog;
  with_cog.cog_from_rear_contact_in = 3;
  with_cog.cog_to_front_contact_in = 2;
  EXPECT_EQ(evaluator.evaluate(with_cog).verdict, Verdict::feasible);
  const Design without_cog;  // the normal loads are NaN
  EXPECT_EQ(evaluator.evaluate(without_cog).verdict, Verdict::limits);
}

TEST(Evaluator, WithoutConstraintsEveryReachingDesignIsFeasible) {
  const Study study = study_from(R"({
    "name": "free",
    "parameters": {"current_limit_a": [40, 80]},
    "objective": {"minimize": "time_to_distance_s", "distance_m": 3}
  })");
  const Evaluator evaluator(study);
  Design odd;
  odd.front_wheel_diameter_in = 4.0;
  odd.rear_wheel_diameter_in = 1.5;
  odd.rear_pulley_teeth = 40;
  odd.current_limit_a = 5;
  EXPECT_TRUE(evaluator.meets_ride_height(odd));
  EXPECT_TRUE(evaluator.meets_wheel_speed_match(odd));
  const Evaluation e = evaluator.evaluate(odd);
  EXPECT_EQ(e.verdict, Verdict::feasible);
  EXPECT_EQ(e.objective,
            compute_metrics(odd, SimulationSettings{}, 3.0)[Metric::time_to_distance_s]);
}

TEST(Evaluator, MaximisedObjectiveIsTheMetricAndItsRankKeyIsNegated) {
  const Study study = study_from(R"({
    "name": "fast",
    "parameters": {"current_limit_a": [40, 80]},
    "objective": {"maximize": "top_speed_mph"}
  })");
  const Evaluator evaluator(study);
  const Design d;
  const Evaluation e = evaluator.evaluate(d);
  EXPECT_EQ(e.verdict, Verdict::feasible);
  const double top = compute_metrics(d, SimulationSettings{}, std::nullopt)[Metric::top_speed_mph];
  EXPECT_EQ(e.objective, top);
  EXPECT_EQ(evaluator.objective_key(top), -rounded_to_40_bits(top));
  EXPECT_EQ(evaluator.objective_key(20.0), -20.0);
  EXPECT_LT(evaluator.objective_key(20.0), evaluator.objective_key(10.0));  // faster ranks first
}

TEST(Evaluator, MinimisedObjectiveKeyIsTheValueToFortyBits) {
  const Study study = study_from(kShearForceRules);
  const Evaluator evaluator(study);
  EXPECT_EQ(evaluator.objective_key(1.25), 1.25);
  EXPECT_LT(evaluator.objective_key(1.0), evaluator.objective_key(2.0));
  const double t =
      compute_metrics(Design{}, SimulationSettings{}, 16 * kFt)[Metric::time_to_distance_s];
  EXPECT_EQ(evaluator.objective_key(t), rounded_to_40_bits(t));
  // 1 + 2^-39 needs 40 bits and is kept; 2^-41 more than 1 is round-off.
  EXPECT_EQ(evaluator.objective_key(1.0 + std::ldexp(1.0, -39)), 1.0 + std::ldexp(1.0, -39));
  EXPECT_EQ(evaluator.objective_key(1.0 + std::ldexp(1.0, -41)), 1.0);
}

TEST(Evaluator, ObjectiveKeyTiesObjectivesThatDifferOnlyByRoundOff) {
  // Top speeds of the same K_sys reached through other parts (sweep_test's max-top-speed study).
  const double a = 19.648341553630477;
  const double b = 19.648341553630484;
  ASSERT_NE(a, b);
  const Study fast = study_from(top_speed_study(""));
  const Study quick = study_from(kShearForceRules);
  for (const Study* s : {&fast, &quick}) {
    const Evaluator evaluator(*s);
    EXPECT_EQ(evaluator.objective_key(a), evaluator.objective_key(b));
    // A real difference, 1e-9 relative, still orders.
    EXPECT_NE(evaluator.objective_key(a), evaluator.objective_key(a * (1 + 1e-9)));
  }
  EXPECT_LT(Evaluator(quick).objective_key(a), Evaluator(quick).objective_key(a * (1 + 1e-9)));
  EXPECT_GT(Evaluator(fast).objective_key(a), Evaluator(fast).objective_key(a * (1 + 1e-9)));
}

TEST(Evaluator, EulerMethodStudyUsesTheEulerMetrics) {
  const Study study = study_from(R"({
    "name": "euler",
    "parameters": {"current_limit_a": [40, 80]},
    "simulation": {"method": "euler", "time_step_s": 0.01, "total_time_s": 3},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 12}
  })");
  const Design d;
  SimulationSettings euler;
  euler.method = Method::euler;
  euler.time_step_s = 0.01;
  euler.total_time_s = 3;
  const double want = compute_metrics(d, euler, 12 * kFt)[Metric::time_to_distance_s];
  const double exact_time =
      compute_metrics(d, SimulationSettings{}, 12 * kFt)[Metric::time_to_distance_s];
  ASSERT_NE(want, exact_time);  // else this test could not tell the methods apart
  EXPECT_EQ(Evaluator(study).evaluate(d).objective, want);
}

}  // namespace
}  // namespace drivesweep
