#include "drivesweep/study/study_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "support/paths.hpp"
#include "support/problems.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;
using ::testing::SizeIs;

using test::study_from;
using test::study_problems;

// The values of `name` in a study whose parameters are `parameters` (a JSON object's body).
std::vector<double> axis_values(std::string_view parameters, std::string_view name) {
  const Study study = study_from("{\"parameters\": {" + std::string(parameters) + "}}");
  const ParameterAxis* axis = study.axis(find_parameter(name));
  if (axis == nullptr) {
    ADD_FAILURE() << name << " is not an axis of the study";
    return {};
  }
  return axis->values;
}

// --- ranges {"from", "to", "step"} ------------------------------------------------------------

TEST(StudyLoaderRange, KeepsToDespiteRoundOff) {
  const std::vector<double> wheels =
      axis_values(R"("front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "step": 0.25})",
                  "front_wheel_diameter_in");
  ASSERT_THAT(wheels, SizeIs(13));
  EXPECT_EQ(wheels.front(), 1.5);
  EXPECT_EQ(wheels.back(), 4.5);

  // 0.1 + 2 * 0.1 is 0.30000000000000004: the range still ends on `to`, exactly.
  const std::vector<double> factors =
      axis_values(R"("speed_factor": {"from": 0.1, "to": 0.3, "step": 0.1})", "speed_factor");
  EXPECT_THAT(factors, ElementsAre(0.1, 0.2, 0.3));
}

TEST(StudyLoaderRange, ValuesAreFromPlusIStepNotAccumulated) {
  // Accumulating 0.1 eleven times would give 0.7999999999999999, 0.8999999999999999, ...;
  // from + i * step gives these (the last is `to`).
  const std::vector<double> limits =
      axis_values(R"("current_limit_a": {"from": 0, "to": 1, "step": 0.1})", "current_limit_a");
  const std::vector<double> expected{
      0.0, 0.1, 0.2, 0.30000000000000004, 0.4, 0.5, 0.6000000000000001, 0.7000000000000001,
      0.8, 0.9, 1.0};
  EXPECT_THAT(limits, ElementsAreArray(expected));

  const std::vector<double> factors =
      axis_values(R"("speed_factor": {"from": 0.1, "to": 1, "step": 0.1})", "speed_factor");
  const std::vector<double> expected_factors{
      0.1, 0.2, 0.30000000000000004, 0.4, 0.5, 0.6, 0.7000000000000001, 0.8, 0.9, 1.0};
  EXPECT_THAT(factors, ElementsAreArray(expected_factors));
}

TEST(StudyLoaderRange, StopsBeforeToWhenStepDoesNotReachIt) {
  EXPECT_THAT(
      axis_values(R"("gearbox_reduction": {"from": 1, "to": 2, "step": 0.3})", "gearbox_reduction"),
      ElementsAre(1.0, 1.3, 1.6, 1.9));
}

TEST(StudyLoaderRange, ToothCountsAreWholeNumbers) {
  const std::vector<double> teeth = axis_values(
      R"("front_pulley_teeth": {"from": 12, "to": 40, "step": 1})", "front_pulley_teeth");
  ASSERT_THAT(teeth, SizeIs(29));
  for (std::size_t i = 0; i < teeth.size(); ++i) EXPECT_EQ(teeth[i], 12.0 + static_cast<double>(i));
}

TEST(StudyLoaderRange, SingleValueWhenFromEqualsTo) {
  EXPECT_THAT(
      axis_values(R"("gearbox_reduction": {"from": 19, "to": 19, "step": 1})", "gearbox_reduction"),
      ElementsAre(19.0));
}

// --- linspace {"from", "to", "count"} ---------------------------------------------------------

TEST(StudyLoaderLinspace, EndpointsAreExact) {
  // from + (to - from) * 3 / 3 would be 0.4099999999999999: the last value is `to` itself.
  const std::vector<double> factors =
      axis_values(R"("speed_factor": {"from": 0.1, "to": 0.41, "count": 4})", "speed_factor");
  ASSERT_THAT(factors, SizeIs(4));
  EXPECT_EQ(factors.front(), 0.1);
  EXPECT_EQ(factors.back(), 0.41);

  EXPECT_THAT(axis_values(R"("front_wheel_diameter_in": {"from": 1.5, "to": 4.5, "count": 7})",
                          "front_wheel_diameter_in"),
              ElementsAre(1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5));
}

TEST(StudyLoaderLinspace, CountOneIsFrom) {
  EXPECT_THAT(axis_values(R"("gearbox_reduction": {"from": 10, "to": 20, "count": 1})",
                          "gearbox_reduction"),
              ElementsAre(10.0));
}

// --- lists, scalars, bare intervals -----------------------------------------------------------

TEST(StudyLoaderAxis, ListKeepsTheStudysOrder) {
  EXPECT_THAT(axis_values(R"("gearbox_reduction": [19, 12, 15.5])", "gearbox_reduction"),
              ElementsAre(19.0, 12.0, 15.5));
}

TEST(StudyLoaderAxis, ScalarSetsTheBaseDesign) {
  const Study study = study_from(R"({"parameters": {"gearbox_reduction": 15}})");
  EXPECT_EQ(study.base.gearbox_reduction, 15.0);
  ASSERT_THAT(study.axes, SizeIs(1));
  EXPECT_FALSE(study.axes[0].varies());
}

TEST(StudyLoaderAxis, BareIntervalIsContinuous) {
  const Study study =
      study_from(R"({"parameters": {"gearbox_reduction": {"from": 10, "to": 30}}})");
  const ParameterAxis* axis = study.axis(find_parameter("gearbox_reduction"));
  ASSERT_NE(axis, nullptr);
  EXPECT_TRUE(axis->continuous);
  EXPECT_EQ(axis->from, 10.0);
  EXPECT_EQ(axis->to, 30.0);
}

TEST(StudyLoaderAxis, BareWholeNumberIntervalIsEveryWholeNumberInIt) {
  const Study study =
      study_from(R"({"parameters": {"front_pulley_teeth": {"from": 12, "to": 16}}})");
  const ParameterAxis* axis = study.axis(find_parameter("front_pulley_teeth"));
  ASSERT_NE(axis, nullptr);
  EXPECT_FALSE(axis->continuous);
  EXPECT_THAT(axis->values, ElementsAre(12.0, 13.0, 14.0, 15.0, 16.0));
  EXPECT_EQ(axis->written, "12..16");
}

// --- same_as ----------------------------------------------------------------------------------

TEST(StudyLoaderSameAs, ChainsResolveToTheSource) {
  // front_pulley_teeth -> rear_motor_pulley_teeth -> front_motor_pulley_teeth = [28, 30]
  const Study study = study_from(R"({"parameters": {
      "front_pulley_teeth": {"same_as": "rear_motor_pulley_teeth"},
      "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"},
      "front_motor_pulley_teeth": [28, 30]}})");
  const Grid grid(study);
  ASSERT_EQ(grid.size(), std::uint64_t{2});
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const Design d = grid.design_at(i);
    const double expected = i == 0 ? 28.0 : 30.0;
    EXPECT_EQ(d.front_motor_pulley_teeth, expected) << "grid index " << i;
    EXPECT_EQ(d.rear_motor_pulley_teeth, expected) << "grid index " << i;
    EXPECT_EQ(d.front_pulley_teeth, expected) << "grid index " << i;
  }
}

TEST(StudyLoaderSameAs, LinkToAnOmittedParameterTakesItsDefault) {
  const Study study =
      study_from(R"({"parameters": {"rear_pulley_teeth": {"same_as": "front_pulley_teeth"}}})");
  const Design d = Grid(study).design_at(0);
  EXPECT_EQ(d.rear_pulley_teeth, 20.0);
  EXPECT_EQ(d.front_pulley_teeth, 20.0);
}

TEST(StudyLoaderSameAs, CycleIsAnError) {
  const auto problems = study_problems(R"({"parameters": {
      "front_motor_pulley_teeth": {"same_as": "rear_motor_pulley_teeth"},
      "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"}}})");
  ASSERT_THAT(problems, ::testing::Not(::testing::IsEmpty()));
  EXPECT_THAT(problems[0], HasSubstr("s.json: /parameters/"));
  EXPECT_THAT(problems[0], HasSubstr("same_as links form a cycle"));
}

// --- defaults ---------------------------------------------------------------------------------

TEST(StudyLoaderDefaults, OmittedParametersTakeSpecTable5) {
  const Study study = study_from(R"({"parameters": {}})");
  const Design& d = study.base;
  EXPECT_EQ(d.total_weight_lb, 30.0);
  EXPECT_EQ(d.friction_coefficient, 1.0);
  EXPECT_EQ(d.motor_kv_rpm_per_volt, 1400.0);
  EXPECT_EQ(d.battery_voltage_v, 22.2);
  EXPECT_EQ(d.current_limit_a, 80.0);
  EXPECT_EQ(d.speed_factor, 0.85);
  EXPECT_EQ(d.drivetrain_efficiency, 0.80);
  EXPECT_EQ(d.gearbox_reduction, 19.0);
  EXPECT_EQ(d.front_wheel_diameter_in, 2.5);
  EXPECT_EQ(d.front_pulley_teeth, 20.0);
  EXPECT_EQ(d.front_motor_pulley_teeth, 30.0);
  EXPECT_EQ(d.rear_wheel_diameter_in, 3.5);
  EXPECT_EQ(d.rear_pulley_teeth, 28.0);
  EXPECT_EQ(d.rear_motor_pulley_teeth, 30.0);
  EXPECT_EQ(d.front_pulley_inertia_kg_m2, 0.0);
  EXPECT_EQ(d.rear_pulley_inertia_kg_m2, 0.0);
  EXPECT_EQ(d.rotor_inertia_kg_m2, 0.0);
  EXPECT_FALSE(d.has_cog());
  EXPECT_TRUE(study.axes.empty());
  EXPECT_EQ(study.simulation.time_step_s, 0.02);
  EXPECT_EQ(study.simulation.total_time_s, 5.0);
  EXPECT_EQ(study.name, "s");  // the file name without its extension
}

// --- "model" ----------------------------------------------------------------------------

TEST(StudyLoaderModel, TheSpecModelUnlessTheStudySaysPhysical) {
  EXPECT_EQ(study_from("{}").simulation.model, DriveModel::spec);
  EXPECT_EQ(study_from(R"({"model": "spec"})").simulation.model, DriveModel::spec);
  const Study physical = study_from(R"({"model": "physical",
      "parameters": {"motor_resistance_ohm": 0.04, "motors_per_side": [1, 2]}})");
  EXPECT_EQ(physical.simulation.model, DriveModel::physical);
  EXPECT_EQ(physical.base.motor_resistance_ohm, 0.04);
  EXPECT_THAT(physical.axis(find_parameter("motors_per_side"))->values, ElementsAre(1, 2));
}

TEST(StudyLoaderModel, APhysicalStudyRanksByAndLimitsItsSprintMetrics) {
  const Study s = study_from(R"({"model": "physical",
      "parameters": {"motor_resistance_ohm": 0.04, "motor_heat_capacity_j_per_k": 30},
      "constraints": {"limits": [{"metric": "peak_battery_current_a", "max": 120},
                                 {"metric": "min_battery_voltage_v", "min": 19.2},
                                 {"metric": "sprint_temperature_rise_k", "max": 40}]},
      "objective": {"minimize": "sprint_charge_mah", "distance_ft": 16}})");
  ASSERT_TRUE(s.objective.has_value());
  EXPECT_EQ(s.objective->metric, Metric::sprint_charge_mah);
  ASSERT_THAT(s.constraints.limits, SizeIs(3));
  EXPECT_EQ(s.constraints.limits[2].metric, Metric::sprint_temperature_rise_k);
}

// A study whose model cannot be read is not also told that its parameters need another model.
TEST(StudyLoaderModel, AnUnreadableModelIsTheOneProblem) {
  EXPECT_THAT(study_problems(R"({"model": "ohmic", "parameters": {"motor_resistance_ohm": 0.04},
      "constraints": {"limits": [{"metric": "sprint_energy_j", "max": 900}]}})"),
              ElementsAre(R"(s.json: /model = "ohmic"; must be "spec" or "physical")"));
}

TEST(StudyLoaderDefaults, EmptyStudyIsOneDesign) {
  const Study study = study_from("{}");
  EXPECT_EQ(Grid(study).size(), std::uint64_t{1});
  EXPECT_FALSE(study.objective.has_value());
}

// --- objective and distance -------------------------------------------------------------------

TEST(StudyLoaderObjective, DistanceFtConvertsWith0_3048Exactly) {
  // 1 ft = 0.3048 m exactly; 12 * 0.0254 in floating point is 0.30479999999999996.
  for (const double feet : {16.0, 8.0, 2.5}) {
    const Study study = study_from(R"({"objective": {"minimize": "time_to_distance_s",
                                                   "distance_ft": )" +
                                   std::to_string(feet) + "}}");
    ASSERT_TRUE(study.distance_m.has_value());
    EXPECT_EQ(*study.distance_m, feet * 0.3048) << std::setprecision(17) << feet << " ft gives "
                                                << *study.distance_m << " m, not " << feet * 0.3048;
  }
}

TEST(StudyLoaderObjective, DistanceMIsTakenAsGiven) {
  const Study study =
      study_from(R"({"objective": {"maximize": "top_speed_mph", "distance_m": 4.8768}})");
  ASSERT_TRUE(study.objective.has_value());
  EXPECT_TRUE(study.objective->maximize);
  EXPECT_EQ(study.objective->metric, Metric::top_speed_mph);
  ASSERT_TRUE(study.distance_m.has_value());
  EXPECT_EQ(*study.distance_m, 4.8768);
}

// The objective's "then": another metric, minimised or maximised, that breaks a tie on it.
TEST(StudyLoaderObjective, ThenNamesTheTieBreakMetric) {
  const Study study = study_from(R"({"model": "physical",
      "parameters": {"motor_resistance_ohm": 0.04},
      "objective": {"minimize": "time_to_distance_s", "distance_ft": 16,
                    "then": {"maximize": "sprint_charge_mah"}}})");
  ASSERT_TRUE(study.objective && study.objective->then);
  EXPECT_EQ(study.objective->then->metric, Metric::sprint_charge_mah);
  EXPECT_TRUE(study.objective->then->maximize);
  EXPECT_FALSE(study_from(R"({"objective": {"minimize": "top_speed_mph"}})").objective->then);
}

TEST(StudyLoaderObjective, BadThenIsOneLineWithItsPointer) {
  const auto problem = [](const std::string& then, const std::string& model = "") {
    const auto problems = study_problems(R"({)" + model + R"("objective": {
        "minimize": "time_to_distance_s", "distance_ft": 16, "then": )" +
                                         then + "}}");
    EXPECT_EQ(problems.size(), 1u) << then << ": " << testing::PrintToString(problems);
    return problems.empty() ? std::string() : problems.front();
  };
  EXPECT_THAT(
      problem(R"({"minimize": "top_sped_mph"})"),
      HasSubstr("s.json: /objective/then/minimize = \"top_sped_mph\"; not a metric; did you mean "
                "\"top_speed_mph\"?"));
  EXPECT_THAT(problem(R"("sprint_charge_mah")"),
              HasSubstr("s.json: /objective/then = \"sprint_charge_mah\"; must be an object"));
  EXPECT_THAT(problem(R"({})"), HasSubstr("s.json: /objective/then: needs \"minimize\" or "
                                          "\"maximize\" with a metric name"));
  EXPECT_THAT(problem(R"({"minimize": "top_speed_mph", "maximize": "max_accel_g"})"),
              HasSubstr("s.json: /objective/then: give one of \"minimize\" or \"maximize\""));
  EXPECT_THAT(problem(R"({"minimise": "top_speed_mph"})"),
              HasSubstr("s.json: /objective/then/minimise: unknown key"));
  EXPECT_THAT(problem(R"({"minimize": "time_to_distance_s"})"),
              HasSubstr("s.json: /objective/then/minimize = \"time_to_distance_s\"; is the "
                        "objective's own metric"));
  EXPECT_EQ(problem(R"({"minimize": "sprint_charge_mah"})"),
            "s.json: /objective/then: sprint_charge_mah needs \"model\": \"physical\" (the spec "
            "model does not compute it)");
}

// --- problems ---------------------------------------------------------------------------------

TEST(StudyLoaderProblems, AllReportedAtOnce) {
  const auto problems = study_problems(R"({
    "parameters": {
      "total_weight_lb": 0,
      "front_pulley_teeth": {"from": 12, "to": 40, "step": 0},
      "ride_hieght": 1
    }
  })");
  ASSERT_THAT(problems, SizeIs(3));
  // Problems name the file and the JSON pointer, the value and the rule.
  EXPECT_THAT(problems, ::testing::Contains(
                            HasSubstr("s.json: /parameters/total_weight_lb = 0; must be > 0")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr(
                            "s.json: /parameters/front_pulley_teeth/step = 0; must be > 0")));
  EXPECT_THAT(problems,
              ::testing::Contains(HasSubstr("s.json: /parameters/ride_hieght: unknown parameter")));
}

TEST(StudyLoaderProblems, ProblemsAcrossSectionsAreAllReported) {
  const auto problems = study_problems(R"({
    "parameters": {"speed_factor": 1.2},
    "simulation": {"method": "rk4"},
    "objective": {"minimize": "top_sped_mph"},
    "output": {"top": 0}
  })");
  ASSERT_THAT(problems, SizeIs(4));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("/parameters/speed_factor = 1.2")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("/simulation/method = \"rk4\"")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("did you mean \"top_speed_mph\"?")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("/output/top = 0")));
}

TEST(StudyLoaderProblems, UnknownKeyHasAHint) {
  const auto problems = study_problems(R"({"constraints": {"ride_hieght": {}}})");
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_EQ(problems[0],
            "s.json: /constraints/ride_hieght: unknown key; did you mean \"ride_height\"?");
}

TEST(StudyLoaderProblems, ToothCountMustBeWhole) {
  const auto problems = study_problems(R"({"parameters": {"rear_pulley_teeth": [28, 28.5]}})");
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_THAT(problems[0], HasSubstr("/parameters/rear_pulley_teeth/1 = 28.5"));
  EXPECT_THAT(problems[0], HasSubstr("whole number of teeth"));
}

TEST(StudyLoaderProblems, LoadStudyFileNamesTheFile) {
  const std::filesystem::path file = test::test_data_path("bad/range_step_zero.json");
  const auto problems = test::problems_of([&] { (void)load_study_file(file); }, file.string());
  ASSERT_THAT(problems, SizeIs(1));
  EXPECT_EQ(problems[0], file.string() + ": /parameters/front_pulley_teeth/step = 0; must be > 0");
}

// --- warnings ---------------------------------------------------------------------------------

TEST(StudyLoaderWarnings, ImplausibleValuesAreReadWithAWarningAtTheirPointer) {
  // A list element and a range's end: each value outside its plausible range, where it is.
  const Study study =
      study_from(R"({"parameters": {"battery_voltage_v": [22.2, 100],)"
                 R"( "front_wheel_diameter_in": {"from": 2, "to": 60, "step": 58}}})");
  EXPECT_THAT(axis_values(R"("battery_voltage_v": [22.2, 100])", "battery_voltage_v"),
              ElementsAre(22.2, 100));
  EXPECT_THAT(
      study.warnings,
      ElementsAre("s.json: /parameters/battery_voltage_v/1 = 100; outside the plausible range for "
                  "a robot drive, 3 to 60 V",
                  "s.json: /parameters/front_wheel_diameter_in/to = 60; outside the plausible "
                  "range for a robot drive, 0.5 to 12 in; a metric length written in inches? "
                  "60 mm = 2.362 in"));
}

TEST(StudyLoaderWarnings, PlausibleStudiesHaveNone) {
  for (const char* name : {"shear-force-sweep.json", "shear-force-wide.json", "shear-force.json"}) {
    EXPECT_THAT(load_study_file(test::study_path(name)).warnings, SizeIs(0)) << name;
  }
}

// --- the shipped studies ----------------------------------------------------------------------

TEST(StudyLoaderShipped, ShearForceSweepGrid) {
  const Study study = load_study_file(test::study_path("shear-force-sweep.json"));
  EXPECT_EQ(study.name, "shear-force-sweep");
  // 29 x 29 driven pulleys, 13 x 13 wheels, 7 current limits.
  EXPECT_EQ(Grid(study).size(), std::uint64_t{29 * 29 * 13 * 13 * 7});
  EXPECT_EQ(raw_grid_size(study), 994903.0);
  ASSERT_TRUE(study.distance_m.has_value());
  ASSERT_TRUE(study.objective.has_value());
  EXPECT_EQ(study.objective->metric, Metric::time_to_distance_s);
  EXPECT_FALSE(study.objective->maximize);
  EXPECT_EQ(study.top, std::size_t{20});
}

}  // namespace
}  // namespace drivesweep
