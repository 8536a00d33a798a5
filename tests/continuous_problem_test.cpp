// Tests of ContinuousProblem (src/search/continuous_problem.cpp) and its multi-start driver, the
// problem NLopt is given: its variables and their bounds, the constraints it gets and those
// eliminated analytically, the design at a point, and what a run finds. Expected values are hand
// calculations written out here: interval ends from the ride-height offset, eq. (23)'s rear pulley
// by tooth ratios, and the analytic optimum of the spec's model (K* = tau_0 / (mu m g), eqs. 60-68,
// 72).

#include "drivesweep/search/continuous_problem.hpp"
#include "drivesweep/search/multi_start.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/search/search_space.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using Mode = ContinuousProblem::Mode;
using namespace test::spec_units;
using test::near_rel;

const ParameterInfo* p(const char* name) { return find_parameter(name); }

// A search study: the parameters and constraints given, the top speed maximised.
Study search_study(const std::string& parameters, const std::string& constraints = "") {
  return test::study_from(test::StudyText{.parameters = parameters,
                                          .constraints = constraints,
                                          .objective = R"("maximize": "top_speed_mph")",
                                          .search = R"("method": "nlopt")"});
}

// The relaxation of a search study over `parameters` under `constraints`, with the study, its
// evaluation and the space it refers to.
struct Relaxation {
  Study study;
  StudyEvaluation evaluation;
  SearchSpace space;
  ContinuousProblem problem;
  explicit Relaxation(const std::string& parameters, const std::string& constraints = "")
      : study(search_study(parameters, constraints)),
        evaluation(study),
        space(study),
        problem(evaluation, space, Mode::relaxation, space.base()) {}
};

// --- variables -------------------------------------------------------------------------------

constexpr const char* kThreeAxes = R"("gearbox_reduction": [12, 19, 15],
    "front_wheel_diameter_in": {"from": 2, "to": 3}, "current_limit_a": [40, 80])";

TEST(ContinuousProblem, TheRelaxationVariesEveryAxisOverItsLeastToLargestValue) {
  const Relaxation r(kThreeAxes);
  ASSERT_EQ(r.problem.dimension(), 3u);
  // parameter_table order: current, gearbox, front wheel.
  const std::vector<ProblemVariable>& v = r.problem.variables();
  EXPECT_EQ(r.space.axes()[v[0].axis].parameter, p("current_limit_a"));
  EXPECT_EQ(v[0].lo, 40);
  EXPECT_EQ(v[0].hi, 80);
  EXPECT_EQ(r.space.axes()[v[1].axis].parameter, p("gearbox_reduction"));
  EXPECT_EQ(v[1].lo, 12);
  EXPECT_EQ(v[1].hi, 19);
  EXPECT_EQ(v[2].lo, 2);
  EXPECT_EQ(v[2].hi, 3);
  EXPECT_TRUE(r.problem.constraints().empty());
  EXPECT_TRUE(r.problem.eliminations().empty());
  EXPECT_FALSE(r.problem.infeasible());
  EXPECT_EQ(r.problem.centre(), (std::vector<double>{60, 15.5, 2.5}));
}

TEST(ContinuousProblem, DesignAtAPointSetsTheVariablesAndCoordinatesClampToTheBounds) {
  const Relaxation r(kThreeAxes);
  const std::vector<double> x{50, 13, 2.7};
  const Design d = r.problem.design_at(x);
  EXPECT_EQ(d.current_limit_a, 50);
  EXPECT_EQ(d.gearbox_reduction, 13);
  EXPECT_EQ(d.front_wheel_diameter_in, 2.7);
  EXPECT_EQ(d.rear_wheel_diameter_in, Design{}.rear_wheel_diameter_in);
  EXPECT_EQ(r.problem.coordinates_of(d), x);
  Design outside = d;
  outside.current_limit_a = 100;
  outside.gearbox_reduction = 10;
  EXPECT_EQ(r.problem.coordinates_of(outside), (std::vector<double>{80, 12, 2.7}));
}

TEST(ContinuousProblem, ACombinationVariesOnlyTheContinuousAxesAroundTheFixedDesign) {
  const Study study = search_study(kThreeAxes);
  const SearchSpace space(study);
  Design fixed = space.base();
  fixed.current_limit_a = 40;
  fixed.gearbox_reduction = 19;
  const StudyEvaluation evaluation(study);
  const ContinuousProblem problem(evaluation, space, Mode::combination, fixed);
  ASSERT_EQ(problem.dimension(), 1u);
  EXPECT_EQ(space.axes()[problem.variables()[0].axis].parameter, p("front_wheel_diameter_in"));
  const Design d = problem.design_at(std::vector<double>{2.4});
  EXPECT_EQ(d.current_limit_a, 40);
  EXPECT_EQ(d.gearbox_reduction, 19);
  EXPECT_EQ(d.front_wheel_diameter_in, 2.4);
}

// --- ride height ---------------------------------------------------------------------------

constexpr const char* kLevelAtTolerance0 =
    R"("ride_height": {"rear_radius_minus_front_radius_in": 0.5})";

TEST(ContinuousProblem, RideHeightAtToleranceZeroFixesTheRearWheelFromTheFront) {
  // d_b = d_f + 2 (0.5 in); d_b in 2..4 leaves d_f in max(1.5, 2 - 1)..min(3.5, 4 - 1).
  const Relaxation r(R"("front_wheel_diameter_in": {"from": 1.5, "to": 3.5},
                                      "rear_wheel_diameter_in": {"from": 2, "to": 4})",
                     kLevelAtTolerance0);
  ASSERT_EQ(r.problem.dimension(), 1u);
  EXPECT_EQ(r.space.axes()[r.problem.variables()[0].axis].parameter, p("front_wheel_diameter_in"));
  EXPECT_EQ(r.problem.variables()[0].lo, 1.5);
  EXPECT_EQ(r.problem.variables()[0].hi, 3.0);
  ASSERT_EQ(r.problem.eliminations().size(), 1u);
  EXPECT_EQ(r.problem.eliminations()[0].parameter, p("rear_wheel_diameter_in"));
  EXPECT_EQ(r.problem.eliminations()[0].by, Verdict::ride_height);
  EXPECT_EQ(r.problem.eliminations()[0].rule,
            "rear_wheel_diameter_in = front_wheel_diameter_in + 1 (ride_height at tolerance 0)");
  EXPECT_TRUE(r.problem.constraints().empty());
  EXPECT_EQ(r.problem.design_at(std::vector<double>{2.25}).rear_wheel_diameter_in, 3.25);
}

TEST(ContinuousProblem, RideHeightFixesTheFrontWheelWhenOnlyItVaries) {
  const Relaxation r(R"("front_wheel_diameter_in": {"from": 1.5, "to": 3.5},
                                      "rear_wheel_diameter_in": 3.5)",
                     kLevelAtTolerance0);
  EXPECT_EQ(r.problem.dimension(), 0u);
  ASSERT_EQ(r.problem.eliminations().size(), 1u);
  EXPECT_EQ(r.problem.eliminations()[0].rule,
            "front_wheel_diameter_in = rear_wheel_diameter_in - 1 (ride_height at tolerance 0)");
  EXPECT_EQ(r.problem.design_at({}).front_wheel_diameter_in, 2.5);
  EXPECT_FALSE(r.problem.infeasible());
}

TEST(ContinuousProblem, NoFrontWheelInRangeMeetingTheRideHeightIsInfeasibleBeforeAnyRun) {
  // d_f in 1.5..2 needs d_b in 2.5..3, but d_b is 4..5.
  Relaxation r(R"("front_wheel_diameter_in": {"from": 1.5, "to": 2},
                                      "rear_wheel_diameter_in": {"from": 4, "to": 5})",
               kLevelAtTolerance0);
  ASSERT_TRUE(r.problem.infeasible());
  EXPECT_EQ(r.problem.infeasible()->verdict, Verdict::ride_height);
  EXPECT_EQ(r.problem.infeasible()->description,
            "ride_height (rear - front wheel radius = 0.5 in)");
  EXPECT_EQ(r.problem.infeasible()->detail,
            "no front_wheel_diameter_in in its range gives a rear_wheel_diameter_in in 4..5");
  EXPECT_FALSE(r.problem.infeasible()->has_point);
  EXPECT_TRUE(
      solve_from_starts(r.problem, NloptSettings{}, {{"centre", r.problem.centre()}}).empty());
  EXPECT_EQ(r.problem.model_evaluations(), 0u);
  ASSERT_TRUE(r.problem.binding());
  EXPECT_EQ(r.problem.binding()->verdict, Verdict::ride_height);
}

TEST(ContinuousProblem, RideHeightWithAToleranceIsAConstraint) {
  const Relaxation r(R"("front_wheel_diameter_in": {"from": 1.5, "to": 3.5},
                                      "rear_wheel_diameter_in": {"from": 2, "to": 4})",
                     R"("ride_height": {"rear_radius_minus_front_radius_in": 0.5,
                                                     "tolerance_in": 0.1})");
  EXPECT_EQ(r.problem.dimension(), 2u);
  EXPECT_TRUE(r.problem.eliminations().empty());
  ASSERT_EQ(r.problem.constraints().size(), 1u);
  EXPECT_EQ(r.problem.constraints()[0].verdict, Verdict::ride_height);
  EXPECT_EQ(r.problem.constraints()[0].description,
            "ride_height: rear - front wheel radius = 0.5 in within 0.1 in");
}

// --- the wheel-speed match -------------------------------------------------------------------

constexpr const char* kSynced = R"("wheel_speed_match": {"max_mismatch_percent": 0.5})";

// Eq. (23) by tooth ratios, the gearbox cancelling: K_rear = K_front when
// T_bp = T_fp (T_bm / T_fm) (d_b / d_f).
double synced_rear_pulley(const Design& d) {
  return d.front_pulley_teeth * (d.rear_motor_pulley_teeth / d.front_motor_pulley_teeth) *
         (d.rear_wheel_diameter_in / d.front_wheel_diameter_in);
}

TEST(ContinuousProblem, TheRelaxationTakesTheRearPulleyFromTheWheelSpeedMatch) {
  const Relaxation r(R"("front_wheel_diameter_in": {"from": 2, "to": 3},
                                      "rear_pulley_teeth": {"from": 20, "to": 40})",
                     kSynced);
  ASSERT_EQ(r.problem.dimension(), 1u);
  ASSERT_EQ(r.problem.eliminations().size(), 1u);
  EXPECT_EQ(r.problem.eliminations()[0].parameter, p("rear_pulley_teeth"));
  EXPECT_EQ(r.problem.eliminations()[0].by, Verdict::wheel_speed_match);
  // The match stays a constraint, active where the pulley's range clamps it.
  ASSERT_EQ(r.problem.constraints().size(), 1u);
  EXPECT_EQ(r.problem.constraints()[0].description, "wheel_speed_match: mismatch <= 0.5 %");
  for (const double wheel : {2.0, 2.4, 3.0}) {
    SCOPED_TRACE(wheel);
    const Design d = r.problem.design_at(std::vector<double>{wheel});
    EXPECT_TRUE(near_rel(d.rear_pulley_teeth, synced_rear_pulley(d), 1e-14));
    const DriveConstants c = derive_constants(d);
    EXPECT_TRUE(near_rel(c.k_sys_rear_m_per_rad, c.k_sys_front_m_per_rad, 1e-14));
  }
  // Table 5 (T_fp 20, T_fm = T_bm = 30, d_b 3.5 in): 20 * 3.5 / 2.4 teeth.
  EXPECT_TRUE(near_rel(r.problem.design_at(std::vector<double>{2.4}).rear_pulley_teeth,
                       20 * 3.5 / 2.4, 1e-14));
}

TEST(ContinuousProblem, TheSyncedRearPulleyIsClampedToItsRange) {
  // At d_f = 2 in eq. (23) asks for 20 * 3.5 / 2 = 35 teeth, above the range's 30.
  const Relaxation r(R"("front_wheel_diameter_in": {"from": 2, "to": 3},
                                      "rear_pulley_teeth": {"from": 20, "to": 30})",
                     kSynced);
  EXPECT_EQ(r.problem.design_at(std::vector<double>{2.0}).rear_pulley_teeth, 30);
  EXPECT_TRUE(
      near_rel(r.problem.design_at(std::vector<double>{3.0}).rear_pulley_teeth, 70.0 / 3, 1e-14));
}

TEST(ContinuousProblem, ARearPulleyInertiaKeepsTheRearPulleyAVariable) {
  // With an inertia on it the motion depends on T_bp (eq. 44): it cannot be eliminated.
  const Relaxation r(R"("front_wheel_diameter_in": {"from": 2, "to": 3},
                                      "rear_pulley_teeth": {"from": 20, "to": 40},
                                      "rear_pulley_inertia_kg_m2": 1e-4)",
                     kSynced);
  EXPECT_EQ(r.problem.dimension(), 2u);
  EXPECT_TRUE(r.problem.eliminations().empty());
  EXPECT_EQ(r.problem.constraints().size(), 1u);
}

// --- limits ------------------------------------------------------------------------------

TEST(ContinuousProblem, ALimitWithAMinimumAndAMaximumIsTwoConstraints) {
  const Relaxation r(R"("front_wheel_diameter_in": {"from": 2, "to": 3})",
                     R"("limits": [{"metric": "max_accel_g", "max": 0.9},
                    {"metric": "traction_ratio", "min": 1, "max": 2.5}])");
  const std::vector<ProblemConstraint>& c = r.problem.constraints();
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].description, "max_accel_g <= 0.9");
  EXPECT_EQ(c[0].limit, 0u);
  EXPECT_TRUE(c[0].is_max);
  EXPECT_EQ(c[1].description, "traction_ratio >= 1");
  EXPECT_EQ(c[1].limit, 1u);
  EXPECT_FALSE(c[1].is_max);
  EXPECT_EQ(c[2].description, "traction_ratio <= 2.5");
  EXPECT_TRUE(c[2].is_max);
}

// --- runs --------------------------------------------------------------------------------

// Table 5's stall torque and no-load speed, by hand: eqs. (65)-(67) and (66).
constexpr double kStallTorqueNm = 80.0 * 60.0 / (2 * kPi * 1400.0) * 0.80;
constexpr double kNoLoadRadPerS = 1400.0 * 22.2 * 0.85 * 2 * kPi / 60.0;

// The top speed grows with K (eq. 72) and the traction ratio tau_0 / (mu m g K) falls with it
// (eq. 68): the best top speed with traction_ratio >= 1 is at K* = tau_0 / (mu m g).
TEST(ContinuousProblem, ARunFindsTheTopSpeedWhereTheStallTorqueMeetsTheTractionLimit) {
  Relaxation r(R"("front_wheel_diameter_in": {"from": 2, "to": 10})",
               R"("limits": [{"metric": "traction_ratio", "min": 1}])");
  const double weight_per_side = 30.0 / 2 * kLb * kG;
  const double k_star = kStallTorqueNm / (1.0 * weight_per_side);
  const double wheel_star_in = 2 * k_star * 19.0 * (20.0 / 30.0) / kIn;  // K = r / (G R_f)
  const std::vector<RunRecord> runs =
      solve_from_starts(r.problem, NloptSettings{}, {{"centre", r.problem.centre()}});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].start, "centre");
  EXPECT_TRUE(runs[0].summary.succeeded()) << runs[0].summary.brief_report();
  ASSERT_TRUE(r.problem.points().best());
  EXPECT_TRUE(
      near_rel(r.problem.points().best()->design.front_wheel_diameter_in, wheel_star_in, 1e-6));
  EXPECT_TRUE(near_rel(r.problem.points().best()->objective, k_star * kNoLoadRadPerS / kMph, 1e-6));
  EXPECT_GE(r.problem.points().best()->metrics[Metric::traction_ratio], 1.0);
  ASSERT_TRUE(runs[0].best_objective);
  EXPECT_EQ(*runs[0].best_objective, r.problem.points().best()->objective);
  EXPECT_GT(r.problem.model_evaluations(), 0u);
}

// No gearbox in 15..19 reaches 1000 mph: nothing is feasible, and the closest point is the top
// speed at G = 15, the most the interval allows (eq. 72 by hand).
TEST(ContinuousProblem, WithNothingFeasibleTheBindingLimitAndTheClosestValueAreKept) {
  Relaxation r(R"("gearbox_reduction": {"from": 15, "to": 19})",
               R"("limits": [{"metric": "top_speed_mph", "min": 1000}])");
  (void)solve_from_starts(r.problem, NloptSettings{}, {{"centre", r.problem.centre()}});
  EXPECT_FALSE(r.problem.points().best());
  ASSERT_TRUE(r.problem.binding());
  EXPECT_EQ(r.problem.binding()->verdict, Verdict::limits);
  EXPECT_EQ(r.problem.binding()->description, "top_speed_mph >= 1000");
  EXPECT_TRUE(r.problem.binding()->has_point);
  const double k = 2.5 / 2 * kIn / (15.0 * 20.0 / 30.0);
  EXPECT_TRUE(near_rel(r.problem.binding()->reached, k * kNoLoadRadPerS / kMph, 1e-6));
}

TEST(ContinuousProblem, WithoutVariablesASolveJudgesTheOneDesign) {
  const Study study = search_study(R"("gearbox_reduction": [15, 19])");
  const SearchSpace space(study);
  Design fixed = space.base();
  fixed.gearbox_reduction = 15;
  const StudyEvaluation evaluation(study);
  ContinuousProblem problem(evaluation, space, Mode::combination, fixed);
  ASSERT_EQ(problem.dimension(), 0u);
  EXPECT_TRUE(solve_from_starts(problem, NloptSettings{}, {{"centre", {}}}).empty());
  EXPECT_EQ(problem.model_evaluations(), 1u);
  ASSERT_TRUE(problem.points().best());
  EXPECT_EQ(problem.points().best()->design.gearbox_reduction, 15);
  const double k = 2.5 / 2 * kIn / (15.0 * 20.0 / 30.0);
  EXPECT_TRUE(near_rel(problem.points().best()->objective, k * kNoLoadRadPerS / kMph, 1e-12));
}

}  // namespace
}  // namespace drivesweep
