// Tests of the study's "report" block (src/study/report_section.cpp): what it reads and every
// problem it reports, each naming the file, the JSON pointer, the value and the rule.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/model/parameters.hpp"
#include "support/problems.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::SizeIs;

// A study with a 16 ft objective, one swept axis and a same_as link, plus `report` (the body of
// the "report" object).
std::string study_with_report(std::string_view report) {
  return R"({"parameters": {"front_pulley_teeth": [18, 20, 22],
                            "rear_motor_pulley_teeth": {"same_as": "front_motor_pulley_teeth"}},
             "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
             "report": {)" +
         std::string(report) + "}}";
}

using test::study_from;

// The problems load_study reports for the study with `report`.
std::vector<std::string> problems_of(std::string_view report) {
  return test::study_problems(study_with_report(report));
}

TEST(ReportSection, ReadsParetoSensitivityAndPlots) {
  const Study s = study_from(study_with_report(
      R"("pareto": [{"minimize": "time_to_distance_s"}, {"maximize": "top_speed_mph"}],
         "sensitivity": {"speed_factor": [0.8, 0.9], "friction_coefficient": [0.7, 1.1]},
         "plots": true)"));
  ASSERT_THAT(s.report.pareto, SizeIs(2));
  EXPECT_EQ(s.report.pareto[0].metric, Metric::time_to_distance_s);
  EXPECT_FALSE(s.report.pareto[0].maximize);
  EXPECT_EQ(s.report.pareto[1].metric, Metric::top_speed_mph);
  EXPECT_TRUE(s.report.pareto[1].maximize);
  // parameter_table order (friction before speed factor), whatever the file's order.
  ASSERT_THAT(s.report.sensitivity, SizeIs(2));
  EXPECT_EQ(s.report.sensitivity[0].parameter, find_parameter("friction_coefficient"));
  EXPECT_EQ(s.report.sensitivity[0].low, 0.7);
  EXPECT_EQ(s.report.sensitivity[0].high, 1.1);
  EXPECT_EQ(s.report.sensitivity[1].parameter, find_parameter("speed_factor"));
  EXPECT_TRUE(s.report.plots);
}

TEST(ReportSection, AbsentMeansNothingAsked) {
  const Study s = study_from(R"({"objective": {"maximize": "top_speed_mph"}})");
  EXPECT_TRUE(s.report.pareto.empty());
  EXPECT_TRUE(s.report.sensitivity.empty());
  EXPECT_FALSE(s.report.plots);
}

TEST(ReportSection, UnknownParetoMetricHasAHint) {
  EXPECT_THAT(problems_of(R"("pareto": [{"minimize": "time_to_distanc_s"},
                                        {"maximize": "top_speed_mph"}])"),
              ElementsAre(R"(s.json: /report/pareto/0/minimize = "time_to_distanc_s"; not a )"
                          R"(metric; did you mean "time_to_distance_s"? )"
                          R"((see drivesweep list metrics))"));
}

TEST(ReportSection, FewerThanTwoParetoMetrics) {
  EXPECT_THAT(problems_of(R"("pareto": [{"minimize": "time_to_distance_s"}])"),
              ElementsAre(R"(s.json: /report/pareto = [{"minimize":"time_to_distance_s"}]; )"
                          "needs at least two metrics (a front over one metric is the ranked "
                          "table)"));
  EXPECT_THAT(problems_of(R"("pareto": [])"), ElementsAre(HasSubstr("at least two metrics")));
}

TEST(ReportSection, ParetoItemsNeedExactlyOneDirection) {
  const auto p = problems_of(R"("pareto": [{"minimize": "top_speed_mph",
                                           "maximize": "max_accel_g"},
                                          {"maximise": "max_accel_g"}])");
  EXPECT_THAT(p, ElementsAre(HasSubstr("/report/pareto/0 = "),
                             R"(s.json: /report/pareto/1/maximise: unknown key; did you mean )"
                             R"("maximize"?)",
                             HasSubstr("/report/pareto/1 = {\"maximise\"")));
}

TEST(ReportSection, ParetoMetricTwiceIsAnError) {
  EXPECT_THAT(problems_of(R"("pareto": [{"minimize": "max_accel_g"},
                                        {"maximize": "max_accel_g"}])"),
              ElementsAre(HasSubstr("/report/pareto/1 = {\"maximize\":\"max_accel_g\"}; the "
                                    "metric appears twice")));
}

TEST(ReportSection, ParetoNormalLoadNeedsTheCentreOfGravity) {
  EXPECT_THAT(problems_of(R"("pareto": [{"minimize": "front_normal_load_n"},
                                        {"maximize": "top_speed_mph"}])"),
              ElementsAre("s.json: /report/pareto/0/minimize: front_normal_load_n needs "
                          "cog_from_rear_contact_in and cog_to_front_contact_in"));
}

TEST(ReportSection, SensitivityOutsideThePhysicalRange) {
  EXPECT_THAT(
      problems_of(R"("sensitivity": {"drivetrain_efficiency": [0.7, 1.2],
                                     "friction_coefficient": [0, 1.1]})"),
      ElementsAre("s.json: /report/sensitivity/drivetrain_efficiency/1 = 1.2; must be in (0, 1] "
                  "(the physical range of drivetrain_efficiency)",
                  "s.json: /report/sensitivity/friction_coefficient/0 = 0; must be > 0 (the "
                  "physical range of friction_coefficient)"));
}

TEST(ReportSection, SensitivityLowMustBeBelowHigh) {
  EXPECT_THAT(problems_of(R"("sensitivity": {"speed_factor": [0.9, 0.8]})"),
              ElementsAre("s.json: /report/sensitivity/speed_factor = [0.9,0.8]; low must be < "
                          "high"));
  EXPECT_THAT(problems_of(R"("sensitivity": {"speed_factor": [0.9]})"),
              ElementsAre("s.json: /report/sensitivity/speed_factor = [0.9]; must be [low, "
                          "high], two numbers"));
}

TEST(ReportSection, SensitivityUnknownParameterHasAHint) {
  EXPECT_THAT(problems_of(R"("sensitivity": {"friction_coeficient": [0.7, 1.1]})"),
              ElementsAre(R"(s.json: /report/sensitivity/friction_coeficient: unknown )"
                          R"(parameter; did you mean "friction_coefficient"? )"
                          R"((see drivesweep list parameters))"));
}

TEST(ReportSection, SensitivityNeedsAFixedParameter) {
  EXPECT_THAT(problems_of(R"("sensitivity": {"front_pulley_teeth": [18, 22],
                                             "front_motor_pulley_teeth": [28, 32]})"),
              ElementsAre("s.json: /report/sensitivity/front_motor_pulley_teeth: "
                          "front_motor_pulley_teeth is the source of a same_as link; "
                          "sensitivity takes a parameter the study holds fixed",
                          "s.json: /report/sensitivity/front_pulley_teeth: front_pulley_teeth "
                          "is swept by the study; sensitivity takes a parameter the study holds "
                          "fixed"));
}

TEST(ReportSection, ToothCountRangeMustBeWhole) {
  EXPECT_THAT(problems_of(R"("sensitivity": {"rear_pulley_teeth": [27.5, 29]})"),
              ElementsAre(HasSubstr("/report/sensitivity/rear_pulley_teeth/0 = 27.5; must be a "
                                    "whole number of teeth")));
}

TEST(ReportSection, PlotsMustBeABoolean) {
  EXPECT_THAT(problems_of(R"("plots": "yes")"),
              ElementsAre(R"(s.json: /report/plots = "yes"; must be true or false)"));
}

TEST(ReportSection, HtmlAsksForTheReportPage) {
  EXPECT_TRUE(study_from(study_with_report(R"("html": true)")).report.html);
  EXPECT_FALSE(study_from(study_with_report(R"("html": false)")).report.html);
  EXPECT_FALSE(study_from(study_with_report(R"("plots": true)")).report.html);
  EXPECT_THAT(problems_of(R"("html": 1)"),
              ElementsAre(R"(s.json: /report/html = 1; must be true or false)"));
}

TEST(ReportSection, UnknownKeyHasAHintAndAllProblemsComeAtOnce) {
  const auto p = problems_of(R"("plot": true, "pareto": [{"minimize": "speed"}],
                                "sensitivity": {"speed_factor": [0.8, 1.5]})");
  EXPECT_THAT(p, ElementsAre(R"(s.json: /report/plot: unknown key; did you mean "plots"?)",
                             HasSubstr("/report/pareto = "),
                             HasSubstr("/report/sensitivity/speed_factor/1 = 1.5")));
}

TEST(ReportSection, ReportMustBeAnObject) {
  EXPECT_THAT(test::study_problems(R"({"report": [1]})"),
              ElementsAre("s.json: /report = [1]; must be an object"));
}

}  // namespace
}  // namespace drivesweep
