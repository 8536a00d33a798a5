// Tests of validate(Design) and validate(SimulationSettings): the physical rules of
// docs/study-format.md / spec Sections 10-11, each problem naming its field.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "drivesweep/model/validation.hpp"

namespace drivesweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Each design parameter by its documented name, with a setter written here.
struct Field {
  const char* name;
  std::function<void(Design&, double)> set;
};

const std::vector<Field>& fields() {
  static const std::vector<Field> kFields{
      {"total_weight_lb", [](Design& d, double v) { d.total_weight_lb = v; }},
      {"friction_coefficient", [](Design& d, double v) { d.friction_coefficient = v; }},
      {"motor_kv_rpm_per_volt", [](Design& d, double v) { d.motor_kv_rpm_per_volt = v; }},
      {"battery_voltage_v", [](Design& d, double v) { d.battery_voltage_v = v; }},
      {"current_limit_a", [](Design& d, double v) { d.current_limit_a = v; }},
      {"speed_factor", [](Design& d, double v) { d.speed_factor = v; }},
      {"drivetrain_efficiency", [](Design& d, double v) { d.drivetrain_efficiency = v; }},
      {"gearbox_reduction", [](Design& d, double v) { d.gearbox_reduction = v; }},
      {"front_wheel_diameter_in", [](Design& d, double v) { d.front_wheel_diameter_in = v; }},
      {"front_pulley_teeth", [](Design& d, double v) { d.front_pulley_teeth = v; }},
      {"front_motor_pulley_teeth", [](Design& d, double v) { d.front_motor_pulley_teeth = v; }},
      {"rear_wheel_diameter_in", [](Design& d, double v) { d.rear_wheel_diameter_in = v; }},
      {"rear_pulley_teeth", [](Design& d, double v) { d.rear_pulley_teeth = v; }},
      {"rear_motor_pulley_teeth", [](Design& d, double v) { d.rear_motor_pulley_teeth = v; }},
      {"front_pulley_inertia_kg_m2", [](Design& d, double v) { d.front_pulley_inertia_kg_m2 = v; }},
      {"rear_pulley_inertia_kg_m2", [](Design& d, double v) { d.rear_pulley_inertia_kg_m2 = v; }},
      {"rotor_inertia_kg_m2", [](Design& d, double v) { d.rotor_inertia_kg_m2 = v; }},
      // The physical model's (docs/physical-model.md, "Parameters").
      {"motor_resistance_ohm", [](Design& d, double v) { d.motor_resistance_ohm = v; }},
      {"motor_no_load_current_a", [](Design& d, double v) { d.motor_no_load_current_a = v; }},
      {"motors_per_side", [](Design& d, double v) { d.motors_per_side = v; }},
      {"battery_resistance_ohm", [](Design& d, double v) { d.battery_resistance_ohm = v; }},
      {"esc_battery_current_limit_a",
       [](Design& d, double v) { d.esc_battery_current_limit_a = v; }},
      {"rolling_resistance_coefficient",
       [](Design& d, double v) { d.rolling_resistance_coefficient = v; }},
      {"motor_heat_capacity_j_per_k",
       [](Design& d, double v) { d.motor_heat_capacity_j_per_k = v; }},
      // The match model's (docs/match-model.md, "Parameters").
      {"motor_winding_to_case_k_per_w",
       [](Design& d, double v) { d.motor_winding_to_case_k_per_w = v; }},
      {"motor_case_to_ambient_k_per_w",
       [](Design& d, double v) { d.motor_case_to_ambient_k_per_w = v; }},
      {"motor_case_heat_capacity_j_per_k",
       [](Design& d, double v) { d.motor_case_heat_capacity_j_per_k = v; }},
      {"motor_resistance_temperature_coefficient_per_k",
       [](Design& d, double v) { d.motor_resistance_temperature_coefficient_per_k = v; }},
      {"ambient_temperature_c", [](Design& d, double v) { d.ambient_temperature_c = v; }},
      {"motor_max_winding_temperature_c",
       [](Design& d, double v) { d.motor_max_winding_temperature_c = v; }},
      {"battery_capacity_mah", [](Design& d, double v) { d.battery_capacity_mah = v; }},
      {"wheelbase_in", [](Design& d, double v) { d.wheelbase_in = v; }},
      {"track_width_in", [](Design& d, double v) { d.track_width_in = v; }},
      {"yaw_inertia_kg_m2", [](Design& d, double v) { d.yaw_inertia_kg_m2 = v; }},
  };
  return kFields;
}

// The physical model's parameters, and the model a parameter is checked in.
const char* const kPhysicalOnly[] = {"motor_resistance_ohm",
                                     "motor_no_load_current_a",
                                     "motors_per_side",
                                     "battery_resistance_ohm",
                                     "esc_battery_current_limit_a",
                                     "rolling_resistance_coefficient",
                                     "motor_heat_capacity_j_per_k",
                                     "motor_winding_to_case_k_per_w",
                                     "motor_case_to_ambient_k_per_w",
                                     "motor_case_heat_capacity_j_per_k",
                                     "motor_resistance_temperature_coefficient_per_k",
                                     "ambient_temperature_c",
                                     "motor_max_winding_temperature_c",
                                     "battery_capacity_mah",
                                     "wheelbase_in",
                                     "track_width_in",
                                     "yaw_inertia_kg_m2"};
DriveModel model_of(const std::string& name) {
  for (const char* p : kPhysicalOnly) {
    if (name == p) return DriveModel::physical;
  }
  return DriveModel::spec;
}

// The default design, valid in `model`: the physical model needs the motor's resistance.
Design valid_design(DriveModel model) {
  Design d;
  if (model == DriveModel::physical) d.motor_resistance_ohm = 0.05;
  return d;
}

const Field& field(const std::string& name) {
  for (const Field& f : fields()) {
    if (name == f.name) return f;
  }
  ADD_FAILURE() << "no field " << name;
  return fields().front();
}

// The design with one field set to value is rejected with exactly one problem naming it.
void expect_rejected(const std::string& name, double value) {
  Design d = valid_design(model_of(name));
  field(name).set(d, value);
  const std::vector<RangeProblem> problems = validate(d, model_of(name));
  ASSERT_EQ(problems.size(), 1u) << name << " = " << value;
  EXPECT_EQ(problems[0].field, name) << name << " = " << value;
  EXPECT_FALSE(problems[0].rule.empty()) << name;
  if (std::isnan(value)) {
    EXPECT_TRUE(std::isnan(problems[0].value)) << name;
  } else {
    EXPECT_EQ(problems[0].value, value) << name;
  }
}

void expect_accepted(const std::string& name, double value) {
  Design d = valid_design(model_of(name));
  field(name).set(d, value);
  EXPECT_TRUE(validate(d, model_of(name)).empty()) << name << " = " << value;
}

const char* const kPositive[] = {
    "total_weight_lb",    "friction_coefficient",     "motor_kv_rpm_per_volt",
    "battery_voltage_v",  "gearbox_reduction",        "front_wheel_diameter_in",
    "front_pulley_teeth", "front_motor_pulley_teeth", "rear_wheel_diameter_in",
    "rear_pulley_teeth",  "rear_motor_pulley_teeth",  "motor_resistance_ohm",
    "motors_per_side"};
const char* const kUnitInterval[] = {"speed_factor", "drivetrain_efficiency"};
const char* const kNonNegative[] = {"current_limit_a",
                                    "front_pulley_inertia_kg_m2",
                                    "rear_pulley_inertia_kg_m2",
                                    "rotor_inertia_kg_m2",
                                    "motor_no_load_current_a",
                                    "battery_resistance_ohm",
                                    "rolling_resistance_coefficient"};
const char* const kTeeth[] = {"front_pulley_teeth", "front_motor_pulley_teeth", "rear_pulley_teeth",
                              "rear_motor_pulley_teeth"};

TEST(ValidateDesign, DefaultsAreValid) { EXPECT_TRUE(validate(Design{}).empty()); }

// docs/physical-model.md: R_m is required, B and C_th are "none" unless given (0 here), n is a
// whole number of motors, and B may not pull the pack to 0 V: V_oc - 2 n R_b B > 0.
TEST(ValidatePhysicalDesign, TheMotorResistanceIsRequired) {
  const std::vector<RangeProblem> problems = validate(Design{}, DriveModel::physical);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, "motor_resistance_ohm");
  EXPECT_TRUE(validate(valid_design(DriveModel::physical), DriveModel::physical).empty());
}

TEST(ValidatePhysicalDesign, EachModelChecksOnlyItsOwnParameters) {
  Design d = valid_design(DriveModel::physical);
  d.speed_factor = 7.0;  // not the physical model's
  EXPECT_TRUE(validate(d, DriveModel::physical).empty());
  Design spec;
  spec.motors_per_side = 0.5;  // not the spec model's
  EXPECT_TRUE(validate(spec).empty());
}

TEST(ValidatePhysicalDesign, MotorsPerSideIsAWholeNumberOfMotors) {
  expect_rejected("motors_per_side", 1.5);
  expect_rejected("motors_per_side", 0.0);
  expect_accepted("motors_per_side", 3.0);
  Design d = valid_design(DriveModel::physical);
  d.motors_per_side = 1.5;
  EXPECT_EQ(validate(d, DriveModel::physical)[0].rule, "must be a whole number of motors");
}

// docs/match-model.md: the match's parameters are "not given" at 0 where the rule is > 0; alpha
// is >= 0 (copper's by default); the ambient lies in -40 to 60 C; a winding limit above it.
TEST(ValidatePhysicalDesign, TheMatchsParametersAreNoneAtZeroAndPositiveOtherwise) {
  for (const char* name :
       {"motor_winding_to_case_k_per_w", "motor_case_to_ambient_k_per_w",
        "motor_case_heat_capacity_j_per_k", "motor_max_winding_temperature_c",
        "battery_capacity_mah", "wheelbase_in", "track_width_in", "yaw_inertia_kg_m2"}) {
    expect_accepted(name, 0.0);
    expect_accepted(name, 100.0);
    expect_rejected(name, -1.0);
    expect_rejected(name, kNaN);
    expect_rejected(name, kInf);
  }
  expect_accepted("motor_resistance_temperature_coefficient_per_k", 0.0);
  expect_rejected("motor_resistance_temperature_coefficient_per_k", -0.001);
  EXPECT_EQ(Design{}.motor_resistance_temperature_coefficient_per_k, 0.00393);
}

TEST(ValidatePhysicalDesign, TheAmbientLiesBetweenMinus40And60AndTheWindingLimitAboveIt) {
  expect_accepted("ambient_temperature_c", -40.0);
  expect_accepted("ambient_temperature_c", 60.0);
  expect_accepted("ambient_temperature_c", 0.0);
  expect_rejected("ambient_temperature_c", -40.5);
  expect_rejected("ambient_temperature_c", 61.0);
  expect_rejected("ambient_temperature_c", kNaN);
  Design d = valid_design(DriveModel::physical);
  d.ambient_temperature_c = 61.0;
  EXPECT_EQ(validate(d, DriveModel::physical)[0].rule, "must be from -40 to 60 C");
  d.ambient_temperature_c = 40.0;
  d.motor_max_winding_temperature_c = 40.0;
  const std::vector<RangeProblem> problems = validate(d, DriveModel::physical);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, "motor_max_winding_temperature_c");
  EXPECT_EQ(problems[0].rule, "must be > ambient_temperature_c (40 C)");
  d.motor_max_winding_temperature_c = 40.5;
  EXPECT_TRUE(validate(d, DriveModel::physical).empty());
}

TEST(ValidatePhysicalDesign, BatteryLimitAndHeatCapacityAreNoneAtZeroAndPositiveOtherwise) {
  for (const char* name : {"esc_battery_current_limit_a", "motor_heat_capacity_j_per_k"}) {
    expect_accepted(name, 0.0);
    expect_accepted(name, 30.0);
    expect_rejected(name, -1.0);
    expect_rejected(name, kNaN);
    expect_rejected(name, kInf);
  }
}

TEST(ValidatePhysicalDesign, ABatteryLimitMustLeaveThePackAVoltage) {
  Design d = valid_design(DriveModel::physical);
  d.battery_resistance_ohm = 0.05;
  d.motors_per_side = 2.0;
  d.esc_battery_current_limit_a = 22.2 / (4.0 * 0.05);  // V_oc - M R_b B = 0
  const std::vector<RangeProblem> problems = validate(d, DriveModel::physical);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, "esc_battery_current_limit_a");
  EXPECT_EQ(problems[0].rule,
            "must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm): V_oc - M "
            "R_b B must be > 0");
  d.esc_battery_current_limit_a = 110.9;
  EXPECT_TRUE(validate(d, DriveModel::physical).empty());
}

TEST(ValidateDesign, EveryDesignParameterIsChecked) {
  // The fields written out here are exactly the table's non-centre-of-gravity parameters.
  std::size_t n = 0;
  for (const ParameterInfo& p : parameter_table()) {
    if (std::string(p.name).rfind("cog_", 0) == 0) continue;
    ++n;
    bool found = false;
    for (const Field& f : fields()) found = found || p.name == f.name;
    EXPECT_TRUE(found) << p.name;
  }
  EXPECT_EQ(n, fields().size());
}

TEST(ValidateDesign, PositiveParametersRejectZeroNegativeNaNAndInfinity) {
  for (const char* name : kPositive) {
    expect_rejected(name, 0.0);
    expect_rejected(name, -1.0);
    expect_rejected(name, kNaN);
    expect_rejected(name, kInf);
    expect_accepted(name, 2.0);
  }
}

TEST(ValidateDesign, EfficiencyAndSpeedFactorMustBeInTheUnitInterval) {
  for (const char* name : kUnitInterval) {
    expect_rejected(name, 0.0);
    expect_rejected(name, -0.5);
    expect_rejected(name, 1.0000001);
    expect_rejected(name, 2.0);
    expect_rejected(name, kNaN);
    expect_accepted(name, 1.0);
    expect_accepted(name, 1e-3);
    expect_rejected(name, 1e-6);  // below the hard bound: the model's arithmetic breaks down
  }
}

TEST(ValidateDesign, ValuesPastTheHardBoundsAreProblems) {
  // Meaningless to the model's arithmetic, whatever the rule's sign says: a 1e308 in wheel, a
  // 1e6 V battery, 2^64 teeth, a 1e-308 lb robot.
  expect_rejected("front_wheel_diameter_in", 1e308);
  expect_rejected("battery_voltage_v", 1e6);
  expect_rejected("rear_pulley_teeth", 18446744073709551616.0);
  expect_rejected("total_weight_lb", 1e-308);
  expect_rejected("current_limit_a", 1e6);
  expect_rejected("rotor_inertia_kg_m2", 1e4);
  // The bounds themselves are allowed: 0.001 to 10000 in, 10000 teeth, 0.001 to 100000 lb.
  expect_accepted("front_wheel_diameter_in", 10000.0);
  expect_accepted("front_wheel_diameter_in", 0.001);
  expect_accepted("rear_pulley_teeth", 10000.0);
  expect_accepted("total_weight_lb", 0.001);
  expect_accepted("total_weight_lb", 100000.0);
}

TEST(ValidateDesign, CurrentLimitAndInertiasMayBeZeroButNotNegative) {
  for (const char* name : kNonNegative) {
    expect_accepted(name, 0.0);
    expect_accepted(name, 1e-4);
    expect_rejected(name, -1e-9);
    expect_rejected(name, kNaN);
    expect_rejected(name, kInf);
  }
}

TEST(ValidateDesign, ToothCountsMustBeWholeNumbers) {
  for (const char* name : kTeeth) {
    expect_rejected(name, 20.5);
    expect_rejected(name, 19.999);
    expect_accepted(name, 27.0);
  }
}

TEST(ValidateDesign, NonToothParametersMayBeFractional) {
  expect_accepted("gearbox_reduction", 19.2);
  expect_accepted("front_wheel_diameter_in", 2.375);
  expect_accepted("motor_kv_rpm_per_volt", 1400.5);
}

TEST(ValidateDesign, ReportsEveryProblemAtOnce) {
  Design d;
  d.total_weight_lb = -30.0;
  d.speed_factor = 1.5;
  d.rear_pulley_teeth = 26.5;
  const std::vector<RangeProblem> problems = validate(d);
  ASSERT_EQ(problems.size(), 3u);
  std::vector<std::string> names;
  for (const RangeProblem& p : problems) names.push_back(p.field);
  EXPECT_NE(std::find(names.begin(), names.end(), "total_weight_lb"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "speed_factor"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "rear_pulley_teeth"), names.end());
}

TEST(ValidateDesign, CentreOfGravityIsCheckedOnlyWhenGiven) {
  Design d;  // p and q not given (negative)
  EXPECT_TRUE(validate(d).empty());
  d.cog_from_rear_contact_in = 3.0;
  d.cog_to_front_contact_in = 5.0;
  EXPECT_TRUE(validate(d).empty());
  d.cog_from_rear_contact_in = 0.0;  // over the rear contact: allowed
  EXPECT_TRUE(validate(d).empty());
}

TEST(ValidateDesign, CentreOfGravityNeedsPositiveSpan) {
  Design d;
  d.cog_from_rear_contact_in = 0.0;
  d.cog_to_front_contact_in = 0.0;  // p + q = 0: the normal loads (31) divide by zero
  const std::vector<RangeProblem> problems = validate(d);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].field.find("cog_"), std::string::npos);
  EXPECT_NE(problems[0].rule.find("> 0"), std::string::npos);
}

TEST(ValidateDesign, InfiniteCentreOfGravityIsAProblem) {
  Design d;
  d.cog_from_rear_contact_in = kInf;
  d.cog_to_front_contact_in = 5.0;
  const std::vector<RangeProblem> problems = validate(d);
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].field, "cog_from_rear_contact_in");
}

TEST(ValidateDesign, NaNCentreOfGravityIsAProblem) {
  // NaN must fail every rule (style: write !(x > 0) so NaN fails). A NaN p or q is not the
  // "not given" marker (negative), yet has_cog() (p >= 0 && q >= 0) is false for it, so
  // validate() skips both fields and the NaN passes silently.
  Design p_nan;
  p_nan.cog_from_rear_contact_in = kNaN;
  p_nan.cog_to_front_contact_in = 5.0;
  const std::vector<RangeProblem> a = validate(p_nan);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].field, "cog_from_rear_contact_in");
  Design q_nan;
  q_nan.cog_from_rear_contact_in = 3.0;
  q_nan.cog_to_front_contact_in = kNaN;
  const std::vector<RangeProblem> b = validate(q_nan);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].field, "cog_to_front_contact_in");
}

TEST(ValidateDesign, ProblemRulesSayWhatIsAllowed) {
  Design d;
  d.total_weight_lb = 0.0;
  d.drivetrain_efficiency = 1.2;
  d.current_limit_a = -5.0;
  d.front_pulley_teeth = 20.5;
  const std::vector<RangeProblem> problems = validate(d);
  ASSERT_EQ(problems.size(), 4u);
  for (const RangeProblem& p : problems) {
    std::string allowed;
    if (p.field == "total_weight_lb") allowed = "> 0";
    if (p.field == "drivetrain_efficiency") allowed = "(0, 1]";
    if (p.field == "current_limit_a") allowed = ">= 0";
    if (p.field == "front_pulley_teeth") allowed = "whole";
    ASSERT_FALSE(allowed.empty()) << "unexpected field " << p.field;
    EXPECT_NE(p.rule.find(allowed), std::string::npos) << p.field << ": " << p.rule;
  }
}

SimulationSettings settings(double dt, double t_end) {
  SimulationSettings s;
  s.time_step_s = dt;
  s.total_time_s = t_end;
  return s;
}

void expect_settings_problem(const SimulationSettings& s, const std::string& name) {
  const std::vector<RangeProblem> problems = validate(s);
  ASSERT_EQ(problems.size(), 1u) << "dt " << s.time_step_s << " t_end " << s.total_time_s;
  EXPECT_EQ(problems[0].field, name);
  EXPECT_FALSE(problems[0].rule.empty());
}

TEST(ValidateSimulationSettings, DefaultsAreValid) {
  EXPECT_TRUE(validate(SimulationSettings{}).empty());
}

TEST(ValidateSimulationSettings, TimeStepMustBePositiveAndFinite) {
  expect_settings_problem(settings(0.0, 5.0), "time_step_s");
  expect_settings_problem(settings(-0.02, 5.0), "time_step_s");
  expect_settings_problem(settings(kNaN, 5.0), "time_step_s");
  expect_settings_problem(settings(kInf, 5.0), "time_step_s");
}

TEST(ValidateSimulationSettings, TotalTimeMustBePositiveAndFinite) {
  expect_settings_problem(settings(0.02, 0.0), "total_time_s");
  expect_settings_problem(settings(0.02, -5.0), "total_time_s");
  expect_settings_problem(settings(0.02, kNaN), "total_time_s");
  expect_settings_problem(settings(0.02, kInf), "total_time_s");
}

TEST(ValidateSimulationSettings, BothBadGiveTwoProblems) {
  const std::vector<RangeProblem> problems = validate(settings(kNaN, -1.0));
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].field, "time_step_s");
  EXPECT_EQ(problems[1].field, "total_time_s");
}

TEST(ValidateSimulationSettings, TimeStepMustNotExceedTotalTime) {
  expect_settings_problem(settings(6.0, 5.0), "time_step_s");
  EXPECT_TRUE(validate(settings(5.0, 5.0)).empty());
  EXPECT_TRUE(validate(settings(0.0002, 5.0)).empty());
}

TEST(ValidateSimulationSettings, TooManyEulerStepsIsAProblem) {
  // The cap bounds the Euler loop's work; its exact value is the model's choice, so only a
  // clearly excessive count (5e9 steps) and an ordinary fine one (5e5 steps) are pinned here.
  expect_settings_problem(settings(1e-9, 5.0), "time_step_s");
  EXPECT_TRUE(validate(settings(1e-5, 5.0)).empty());
}

TEST(Method, NamesRoundTrip) {
  EXPECT_EQ(to_string(Method::exact), "exact");
  EXPECT_EQ(to_string(Method::euler), "euler");
  EXPECT_EQ(parse_method("exact"), Method::exact);
  EXPECT_EQ(parse_method("euler"), Method::euler);
  EXPECT_FALSE(parse_method("Euler").has_value());
  EXPECT_FALSE(parse_method("rk4").has_value());
}

}  // namespace
}  // namespace drivesweep
