// Tests of the parameter table's metadata: units, descriptions, hard bounds, plausible ranges,
// defaults, and the words lists and warnings use.

#include "drivesweep/model/parameters.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "drivesweep/model/design.hpp"

namespace drivesweep {
namespace {

const ParameterInfo& parameter(std::string_view name) {
  const ParameterInfo* p = find_parameter(name);
  EXPECT_NE(p, nullptr) << name;
  return p != nullptr ? *p : parameter_table().front();
}

// the naming rule: the unit is in the name.
std::string_view unit_from_name(std::string_view name) {
  constexpr std::pair<std::string_view, std::string_view> kSuffixes[] = {{"_lb", "lb"},
                                                                         {"_in", "in"},
                                                                         {"_v", "V"},
                                                                         {"_a", "A"},
                                                                         {"_teeth", "teeth"},
                                                                         {"_kg_m2", "kg m^2"},
                                                                         {"_rpm_per_volt", "rpm/V"},
                                                                         {"_ohm", "ohm"},
                                                                         {"_j_per_k", "J/K"},
                                                                         {"_k_per_w", "K/W"},
                                                                         {"_per_k", "1/K"},
                                                                         {"_mah", "mAh"},
                                                                         {"_c", "C"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    if (name.ends_with(suffix)) return unit;
  }
  return "";
}

TEST(ParameterTable, EveryRowIsDescribedAndItsRangesNest) {
  for (const ParameterInfo& p : parameter_table()) {
    EXPECT_FALSE(p.description.empty()) << p.name;
    EXPECT_EQ(p.unit, unit_from_name(p.name)) << p.name;
    EXPECT_LE(p.hard.min, p.plausible.min) << p.name;
    EXPECT_LE(p.plausible.min, p.plausible.max) << p.name;
    EXPECT_LE(p.plausible.max, p.hard.max) << p.name;
    // The hard bounds meet the rule: each is a value the parameter may take.
    EXPECT_EQ(parameter_rule_violation(p, p.hard.min), "") << p.name;
    EXPECT_EQ(parameter_rule_violation(p, p.hard.max), "") << p.name;
  }
}

TEST(ParameterTable, TheSpecsTable5DesignIsPlausible) {
  for (const ParameterInfo& p : parameter_table()) {
    const auto value = default_value(p);
    if (!value) continue;
    EXPECT_EQ(implausibility(p, *value), "") << p.name << " = " << *value;
  }
}

TEST(ParameterTable, DefaultsAreTable5AndOptionalCentreOfGravityHasNone) {
  EXPECT_EQ(default_value(parameter("front_wheel_diameter_in")), 2.5);
  EXPECT_EQ(default_value(parameter("rear_pulley_teeth")), 28.0);
  EXPECT_EQ(default_value(parameter("rotor_inertia_kg_m2")), 0.0);
  EXPECT_EQ(default_value(parameter("cog_from_rear_contact_in")), std::nullopt);
}

TEST(ParameterTable, PastAHardBoundTheRuleSaysWhichAndWhy) {
  EXPECT_EQ(parameter_rule_violation(parameter("front_wheel_diameter_in"), 1e308),
            "must be <= 10000 in: beyond that the model's arithmetic is meaningless");
  EXPECT_EQ(parameter_rule_violation(parameter("total_weight_lb"), 1e-9),
            "must be >= 0.001 lb: below that the model's arithmetic is meaningless");
  EXPECT_EQ(parameter_rule_violation(parameter("gearbox_reduction"), 2e5),
            "must be <= 100000: beyond that the model's arithmetic is meaningless");
  // The sign rule and the whole-number rule come first.
  EXPECT_EQ(parameter_rule_violation(parameter("front_wheel_diameter_in"), 0.0), "must be > 0");
  EXPECT_EQ(parameter_rule_violation(parameter("front_pulley_teeth"), 20.5),
            "must be a whole number of teeth");
}

TEST(ParameterTable, RulesInWords) {
  EXPECT_EQ(describe_rule(parameter("front_pulley_teeth")), "whole, 1 to 10000 teeth");
  EXPECT_EQ(describe_rule(parameter("drivetrain_efficiency")), "0.001 to 1");
  EXPECT_EQ(describe_rule(parameter("current_limit_a")), "0 to 100000 A");
  EXPECT_EQ(describe_plausible_range(parameter("battery_voltage_v")), "3 to 60 V");
}

TEST(ParameterTable, AnImplausibleLengthNamesTheMetricSlipsThatFit) {
  const ParameterInfo& wheel = parameter("front_wheel_diameter_in");
  const std::string range = "outside the plausible range for a robot drive, 0.5 to 12 in";
  // 60 mm = 60 / 25.4 in = 2.3622 in; as centimetres 23.6 in and as metres 2362 in do not fit.
  EXPECT_EQ(implausibility(wheel, 60),
            range + "; a metric length written in inches? 60 mm = 2.362 in");
  // 0.0635 m = 0.0635 / 0.0254 in = 2.5 in.
  EXPECT_EQ(implausibility(wheel, 0.0635),
            range + "; a metric length written in inches? 0.0635 m = 2.5 in");
  // 15 mm = 0.5906 in and 15 cm = 5.906 in both fit.
  EXPECT_EQ(implausibility(wheel, 15),
            range + "; a metric length written in inches? 15 mm = 0.5906 in or 15 cm = 5.906 in");
  // No slip fits 1000 in (39.37 in as millimetres).
  EXPECT_EQ(implausibility(wheel, 1000), range);
  EXPECT_EQ(implausibility(wheel, 2.5), "");
}

TEST(ParameterTable, AnImplausibleValueOfAnotherKindNamesItsRange) {
  EXPECT_EQ(implausibility(parameter("battery_voltage_v"), 1000),
            "outside the plausible range for a robot drive, 3 to 60 V");
  EXPECT_EQ(implausibility(parameter("gearbox_reduction"), 1000),
            "outside the plausible range for a robot drive, 0.5 to 500");
  EXPECT_EQ(implausibility(parameter("front_pulley_teeth"), 4),
            "outside the plausible range for a robot drive, 8 to 150 teeth");
}

}  // namespace
}  // namespace drivesweep
