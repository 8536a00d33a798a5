#include "drivesweep/io/template_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "support/paths.hpp"
#include "support/problems.hpp"

namespace drivesweep {
namespace {

using Lines = std::vector<std::string>;

using test::file_text;

const std::filesystem::path kReference = test::reference_path("DrivetrainInputTemplate.txt");
const std::filesystem::path kTemplates = test::test_data_path("templates");

// The text with its one occurrence of `from` replaced by `to`.
std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "\"" << from << "\" not in the text";
    return text;
  }
  return text.replace(at, from.size(), to);
}

// The problems InputError lists when reading the file or parsing the text throws it; a test
// failure when it does not.
std::vector<std::string> problems_reading(const std::filesystem::path& path) {
  return test::problems_of([&] { (void)read_template(path); }, path.string());
}
std::vector<std::string> problems_parsing(const std::string& text) {
  return test::problems_of([&] { (void)parse_template(text, "t.txt"); }, text);
}

// The spec's Table 5, written out rather than taken from Design{}'s defaults.
void expect_table5(const TemplateContents& c) {
  EXPECT_DOUBLE_EQ(c.design.total_weight_lb, 30.0);
  EXPECT_DOUBLE_EQ(c.design.gearbox_reduction, 19.0);
  EXPECT_DOUBLE_EQ(c.design.front_wheel_diameter_in, 2.5);
  EXPECT_DOUBLE_EQ(c.design.front_pulley_teeth, 20.0);
  EXPECT_DOUBLE_EQ(c.design.front_motor_pulley_teeth, 30.0);
  EXPECT_DOUBLE_EQ(c.design.rear_wheel_diameter_in, 3.5);
  EXPECT_DOUBLE_EQ(c.design.rear_pulley_teeth, 28.0);
  EXPECT_DOUBLE_EQ(c.design.rear_motor_pulley_teeth, 30.0);
  EXPECT_DOUBLE_EQ(c.design.speed_factor, 0.85);
  EXPECT_DOUBLE_EQ(c.design.drivetrain_efficiency, 0.80);
  EXPECT_DOUBLE_EQ(c.design.motor_kv_rpm_per_volt, 1400.0);
  EXPECT_DOUBLE_EQ(c.design.current_limit_a, 80.0);
  EXPECT_DOUBLE_EQ(c.design.battery_voltage_v, 22.2);
  EXPECT_DOUBLE_EQ(c.design.friction_coefficient, 1.0);
  EXPECT_DOUBLE_EQ(c.settings.time_step_s, 0.02);
  EXPECT_DOUBLE_EQ(c.settings.total_time_s, 5.0);
  EXPECT_EQ(c.settings.method, Method::euler);
}

// A template whose every value differs from Table 5, so a value read from the wrong line or
// left at its default shows.
constexpr std::string_view kNonDefaultTemplate =
    "TotalSimulationTime (s): 3.0\n"
    "TimeStep (s): 0.005\n"
    "Gearbox Reduction: 12.5\n"
    "Front Wheel Diameter (in): 2.0\n"
    "Front Pulley Teeth: 18\n"
    "Motor Pulley Corresponding to Front Pulley Teeth: 24\n"
    "Rear Wheel Diameter (in): 3.0\n"
    "Rear Pulley Teeth: 26\n"
    "Motor Pulley Corresponding to Rear Pulley Teeth: 22\n"
    "Speed_Factor: 0.9\n"
    "Drivetrain_Efficiency: 0.75\n"
    "Kv (rpm/Volt): 1130\n"
    "Current Limit (Amps): 0\n"
    "Battery Voltage (V): 14.8\n"
    "Coefficient of Friction: 0.7\n"
    "Total Weight (lb): 12\n";

TEST(TemplateReader, ReferenceTemplateReadsToTable5Design) {
  expect_table5(read_template(kReference));
}

TEST(TemplateReader, OddSpacingTabsAndCrlfReadTheSameAsTheReference) {
  const std::filesystem::path path = kTemplates / "odd_spacing_crlf.txt";
  const std::string text = file_text(path);
  // The fixture must really have what it tests (a checkout could normalise line endings).
  ASSERT_NE(text.find("\r\n"), std::string::npos);
  ASSERT_NE(text.find('\t'), std::string::npos);
  ASSERT_NE(text.find("Gearbox   Reduction :"), std::string::npos);
  expect_table5(read_template(path));
}

TEST(TemplateParse, AcceptsUtf8ByteOrderMark) {
  expect_table5(parse_template("\xEF\xBB\xBF" + file_text(kReference), "t.txt"));
}

TEST(TemplateParse, EveryLabelSetsItsOwnField) {
  const TemplateContents c = parse_template(kNonDefaultTemplate, "t.txt");
  EXPECT_DOUBLE_EQ(c.settings.total_time_s, 3.0);
  EXPECT_DOUBLE_EQ(c.settings.time_step_s, 0.005);
  EXPECT_DOUBLE_EQ(c.design.gearbox_reduction, 12.5);
  EXPECT_DOUBLE_EQ(c.design.front_wheel_diameter_in, 2.0);
  EXPECT_DOUBLE_EQ(c.design.front_pulley_teeth, 18.0);
  EXPECT_DOUBLE_EQ(c.design.front_motor_pulley_teeth, 24.0);
  EXPECT_DOUBLE_EQ(c.design.rear_wheel_diameter_in, 3.0);
  EXPECT_DOUBLE_EQ(c.design.rear_pulley_teeth, 26.0);
  EXPECT_DOUBLE_EQ(c.design.rear_motor_pulley_teeth, 22.0);
  EXPECT_DOUBLE_EQ(c.design.speed_factor, 0.9);
  EXPECT_DOUBLE_EQ(c.design.drivetrain_efficiency, 0.75);
  EXPECT_DOUBLE_EQ(c.design.motor_kv_rpm_per_volt, 1130.0);
  EXPECT_DOUBLE_EQ(c.design.current_limit_a, 0.0);
  EXPECT_DOUBLE_EQ(c.design.battery_voltage_v, 14.8);
  EXPECT_DOUBLE_EQ(c.design.friction_coefficient, 0.7);
  EXPECT_DOUBLE_EQ(c.design.total_weight_lb, 12.0);
  EXPECT_EQ(c.settings.method, Method::euler);
}

TEST(TemplateParse, PulleyTeethAndTheirMotorPulleysAreNotConfusedInAnyOrder) {
  // The motor-pulley labels contain "Front Pulley Teeth" / "Rear Pulley Teeth"; put them first.
  const std::string text = replaced(
      replaced(std::string(kNonDefaultTemplate),
               "Front Pulley Teeth: 18\nMotor Pulley Corresponding to Front Pulley Teeth: 24\n",
               "Motor Pulley Corresponding to Front Pulley Teeth: 24\nFront Pulley Teeth: 18\n"),
      "Rear Pulley Teeth: 26\nMotor Pulley Corresponding to Rear Pulley Teeth: 22\n",
      "Motor Pulley Corresponding to Rear Pulley Teeth: 22\nRear Pulley Teeth: 26\n");
  const TemplateContents c = parse_template(text, "t.txt");
  EXPECT_DOUBLE_EQ(c.design.front_pulley_teeth, 18.0);
  EXPECT_DOUBLE_EQ(c.design.front_motor_pulley_teeth, 24.0);
  EXPECT_DOUBLE_EQ(c.design.rear_pulley_teeth, 26.0);
  EXPECT_DOUBLE_EQ(c.design.rear_motor_pulley_teeth, 22.0);
}

TEST(TemplateParse, IgnoresOtherLinesWithAColon) {
  const std::string text = "Notes: geared for the 2026 arena\nRobot: Shear Force\n" +
                           std::string(kNonDefaultTemplate) + "Comment:\n";
  EXPECT_DOUBLE_EQ(parse_template(text, "t.txt").design.gearbox_reduction, 12.5);
}

TEST(TemplateParse, ImplausibleValueIsReadWithAWarningNamingItsLine) {
  const std::string text =
      replaced(std::string(kNonDefaultTemplate), "Front Wheel Diameter (in): 2.0",
               "Front Wheel Diameter (in): 60");
  const TemplateContents c = parse_template(text, "t.txt");
  EXPECT_DOUBLE_EQ(c.design.front_wheel_diameter_in, 60.0);
  // Line 4; 60 mm = 60 / 25.4 in. The 0 A current limit on line 13 is implausible too.
  ASSERT_EQ(c.warnings.size(), 2U);
  EXPECT_EQ(c.warnings[0],
            "t.txt:4: Front Wheel Diameter (in) = 60; outside the plausible range for a robot "
            "drive, 0.5 to 12 in; a metric length written in inches? 60 mm = 2.362 in "
            "(front_wheel_diameter_in)");
  EXPECT_EQ(c.warnings[1],
            "t.txt:13: Current Limit (Amps) = 0; outside the plausible range for a robot drive, 1 "
            "to 500 A (current_limit_a)");
}

TEST(TemplateParse, AcceptsLeadingPlusAndExponent) {
  const std::string text = replaced(std::string(kNonDefaultTemplate), "Gearbox Reduction: 12.5",
                                    "Gearbox Reduction: +1.25e1");
  EXPECT_DOUBLE_EQ(parse_template(text, "t.txt").design.gearbox_reduction, 12.5);
}

TEST(TemplateParse, RejectsAnythingButOneFiniteNumber) {
  const struct {
    std::string_view value;
    std::string_view what;
  } cases[] = {
      {"12abc", "is not a number"},       {"12 13", "is not a number"},
      {"19:1", "is not a number"},        {"0x13", "is not a number"},
      {"abc", "is not a number"},         {"+", "is not a number"},
      {"nan", "is not a finite number"},  {"inf", "is not a finite number"},
      {"-inf", "is not a finite number"}, {"1e999", "is out of range"},
  };
  for (const auto& c : cases) {
    const std::string text = replaced(std::string(kNonDefaultTemplate), "Gearbox Reduction: 12.5",
                                      "Gearbox Reduction: " + std::string(c.value));
    EXPECT_EQ(problems_parsing(text), Lines{"t.txt:3: Gearbox Reduction: value \"" +
                                            std::string(c.value) + "\" " + std::string(c.what)})
        << "value " << c.value;
  }
}

TEST(TemplateParse, LabelsAreCaseSensitive) {
  const std::string text = replaced(std::string(kNonDefaultTemplate), "Gearbox Reduction: 12.5",
                                    "gearbox reduction: 12.5");
  EXPECT_EQ(problems_parsing(text), Lines{"t.txt: missing line \"Gearbox Reduction: VALUE\""});
}

TEST(TemplateReader, MissingValueNamesItsLine) {
  const std::filesystem::path path = kTemplates / "missing_value.txt";
  EXPECT_EQ(problems_reading(path), Lines{path.string() + ":11: TimeStep (s): missing value"});
}

TEST(TemplateReader, UnparsableValueNamesLineAndValue) {
  const std::filesystem::path path = kTemplates / "unparsable_value.txt";
  EXPECT_EQ(problems_reading(path),
            Lines{path.string() + ":21: Front Pulley Teeth: value \"abc\" is not a number"});
}

TEST(TemplateReader, MissingLineIsNamedWithItsExpectedForm) {
  const std::filesystem::path path = kTemplates / "missing_line.txt";
  EXPECT_EQ(problems_reading(path),
            Lines{path.string() + ": missing line \"Kv (rpm/Volt): VALUE\""});
}

TEST(TemplateReader, DuplicatedLineNamesBothLines) {
  const std::filesystem::path path = kTemplates / "duplicate_line.txt";
  EXPECT_EQ(problems_reading(path),
            Lines{path.string() + ":42: Current Limit (Amps): duplicate entry (first on line 40)"});
}

TEST(TemplateReader, OutOfRangeValueNamesRuleAndParameter) {
  const std::filesystem::path path = kTemplates / "out_of_range.txt";
  EXPECT_EQ(problems_reading(path),
            Lines{path.string() + ":32: Speed_Factor = 1.2; must be in (0, 1] (speed_factor)"});
}

TEST(TemplateReader, SeveralProblemsAreAllReported) {
  const std::filesystem::path path = kTemplates / "several_problems.txt";
  const std::string p = path.string();
  Lines problems = problems_reading(path);
  std::sort(problems.begin(), problems.end());
  Lines expected{
      p + ":11: TimeStep (s) = 0; must be > 0 (time_step_s)",
      p + ":18: Gearbox Reduction: value \"19abc\" is not a number",
      p + ":21: Front Pulley Teeth = 20.5; must be a whole number of teeth (front_pulley_teeth)",
      p + ":40: Battery Voltage (V) = -22.2; must be > 0 (battery_voltage_v)",
      p + ":47: Coefficient of Friction: duplicate entry (first on line 46)",
      p + ": missing line \"Rear Wheel Diameter (in): VALUE\""};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(problems, expected);
}

TEST(TemplateParse, SimulationSettingsAreCheckedAgainstTheirLines) {
  const std::string long_step =
      replaced(std::string(kNonDefaultTemplate), "TimeStep (s): 0.005", "TimeStep (s): 6");
  EXPECT_EQ(problems_parsing(long_step),
            Lines{"t.txt:2: TimeStep (s) = 6; must be <= total_time_s (time_step_s)"});
  const std::string no_time =
      replaced(std::string(kNonDefaultTemplate), "TotalSimulationTime (s): 3.0",
               "TotalSimulationTime (s): 0");
  EXPECT_EQ(problems_parsing(no_time),
            Lines{"t.txt:1: TotalSimulationTime (s) = 0; must be > 0 (total_time_s)"});
}

TEST(TemplateReader, MissingFileIsReported) {
  const std::filesystem::path path = kTemplates / "no_such_template.txt";
  EXPECT_EQ(problems_reading(path), Lines{path.string() + ": cannot open: no such file"});
}

TEST(TemplateReader, DirectoryIsReported) {
  EXPECT_EQ(problems_reading(kTemplates),
            Lines{kTemplates.string() + ": is a directory, not a file"});
}

TEST(TemplateReader, EmptyFileIsReported) {
  const std::filesystem::path path = kTemplates / "empty.txt";
  ASSERT_TRUE(std::filesystem::is_empty(path));
  EXPECT_EQ(problems_reading(path), Lines{path.string() + ": file is empty"});
  EXPECT_EQ(problems_parsing(" \r\n\t\n"), Lines{"t.txt: file is empty"});
}

TEST(TemplateDetection, TellsATemplateFromJson) {
  EXPECT_TRUE(looks_like_template(file_text(kReference)));
  EXPECT_TRUE(looks_like_template("TotalSimulationTime (s): 5.0\r\n"));
  EXPECT_TRUE(looks_like_template("  Gearbox  Reduction :19"));
  EXPECT_FALSE(looks_like_template(R"({"parameters": {"gearbox_reduction": 19}})"));
  EXPECT_FALSE(looks_like_template("{\n  \"note\": \"Gearbox Reduction: 19\"\n}\n"));
  EXPECT_FALSE(looks_like_template(""));
}

}  // namespace
}  // namespace drivesweep
