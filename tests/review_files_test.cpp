// Tests of the design-review output of a run (review_markdown.cpp, review_json.cpp,
// review_files.cpp, plot_data.cpp): report.md's order, the results.json blocks without NaN or
// infinity, pareto.csv's columns, and the plot data's units and shapes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/report/review_files.hpp"
#include "drivesweep/report/review_observer.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// A small sweep over 1.2 s of motion: at speed factor 0.5 some of the top designs no longer
// reach 16 ft in time (1.23 s and 1.30 s), so the sensitivity holds unreached (infinite) times.
constexpr std::string_view kStudy = R"({
  "parameters": {
    "gearbox_reduction": [10, 14, 19, 24],
    "front_wheel_diameter_in": [2, 2.5, 3],
    "rear_wheel_diameter_in": {"same_as": "front_wheel_diameter_in"},
    "rear_pulley_teeth": {"same_as": "front_pulley_teeth"},
    "current_limit_a": [40, 60, 80]
  },
  "simulation": {"total_time_s": 1.2},
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "output": {"top": 6},
  "report": {"pareto": [{"minimize": "time_to_distance_s"}, {"maximize": "traction_ratio"}],
             "sensitivity": {"speed_factor": [0.5, 0.9]}, "plots": true}
})";

struct Run {
  Study study = test::study_from(kStudy, "t.json");
  SweepResult result;
  DesignReview review;
  Run() {
    SweepOptions o;
    o.jobs = 2;
    o.top = study.top;
    o.make_observer = review_observer_factory(study);
    result = run_sweep(study, o);
    review = make_design_review(study, result);
  }
};

const Run& run() {
  static const Run r;
  return r;
}

std::size_t position(const std::string& text, std::string_view heading) {
  const std::size_t at = text.find(heading);
  EXPECT_NE(at, std::string::npos) << heading << " missing";
  return at;
}

TEST(ReviewFiles, ReportReadsTopToBottomAsAReviewPage) {
  PlotOutcome plots;
  plots.requested = true;
  plots.images.push_back({"speed_time.png", "Speed against time", "caption"});
  const std::string md = report_markdown(run().study, run().result, run().review, plots);
  const std::vector<std::string_view> order{
      "## Question",     "## Assumptions never measured",
      "## Counts",       "## Ranked designs",
      "## Pareto front", "## Sensitivity to the assumptions",
      "## Plots",        "![Speed against time](speed_time.png)"};
  for (std::size_t i = 1; i < order.size(); ++i) {
    EXPECT_LT(position(md, order[i - 1]), position(md, order[i])) << order[i];
  }
  EXPECT_NE(md.find("| speed_factor | 0.85 | 0.5 to 0.9 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| friction_coefficient | 1 | not tested |"), std::string::npos) << md;
  EXPECT_NE(md.find("**knee**"), std::string::npos);
  EXPECT_NE(md.find("fails unreachable"), std::string::npos) << "speed factor 0.5: too slow";
}

TEST(ReviewFiles, ReportSaysWhenThePlotToolIsMissing) {
  PlotOutcome plots;
  plots.requested = true;
  plots.problem =
      "python3 was not found (tried x); install it with `apt-get install "
      "python3-matplotlib`";
  const std::string md = report_markdown(run().study, run().result, run().review, plots);
  EXPECT_NE(md.find("**Plots were asked for but not drawn**: python3 was not found"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("!["), std::string::npos);
  EXPECT_EQ(plot_warning(plots).rfind("warning: plots not drawn: python3 was not found", 0), 0u);
  EXPECT_EQ(plot_warning(PlotOutcome{}), "");
}

TEST(ReviewFiles, JsonBlocksHaveNoNanOrInfinityAndNullForUnreached) {
  const std::string text = results_json(run().study, run().result, run().review);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_TRUE(j.contains("pareto"));
  ASSERT_TRUE(j.contains("sensitivity"));
  EXPECT_EQ(j["pareto"]["metrics"][1]["maximize"], "traction_ratio");
  EXPECT_TRUE(j["pareto"]["complete"].get<bool>());
  std::size_t knees = 0, designs = 0;
  for (const auto& g : j["pareto"]["front"]) {
    knees += g["knee"].get<bool>() ? 1u : 0u;
    designs += g["designs"].get<std::size_t>();
  }
  EXPECT_EQ(knees, 1u);
  EXPECT_EQ(designs, j["pareto"]["designs"].get<std::size_t>());
  bool unreached = false;
  for (const auto& d : j["sensitivity"]["designs"]) {
    ASSERT_EQ(d["cases"].size(), 2u);
    const auto& low = d["cases"][0];
    EXPECT_EQ(low["parameter"], "speed_factor");
    EXPECT_EQ(low["value"], 0.5);
    if (low["objective"].is_null()) {
      unreached = true;
      EXPECT_EQ(low["fails"], "unreachable");
      EXPECT_FALSE(low["meets_constraints"].get<bool>());
    }
  }
  EXPECT_TRUE(unreached);
}

TEST(ReviewFiles, ParetoCsvHasTheColumnsOfResultsCsvAndOneRowPerGroup) {
  ASSERT_TRUE(run().review.pareto);
  const ParetoFront& front = *run().review.pareto;
  const std::string pareto = pareto_csv(run().study, front);
  const std::string results = results_csv(run().study, run().result);
  EXPECT_EQ(pareto.substr(0, pareto.find('\n')), results.substr(0, results.find('\n')));
  std::size_t rows = 0;
  for (char c : pareto) rows += c == '\n' ? 1 : 0;
  EXPECT_EQ(rows, 1 + front.groups.size());
  EXPECT_GE(front.groups.size(), 2u);
}

// The writers show the review they are given and compute none of their own: a review with a
// value no design has (42.25 s to 16 ft) in its Pareto front's first group and in its first
// sensitivity case puts that value in results.json, pareto.csv, plot-data.json and report.md.
TEST(ReviewFiles, EveryFileShowsTheOneReviewItIsGiven) {
  DesignReview review = run().review;
  ASSERT_TRUE(review.pareto && review.sensitivity);
  ASSERT_FALSE(review.pareto->groups.empty());
  ASSERT_FALSE(review.sensitivity->rows.empty());
  ASSERT_FALSE(review.sensitivity->rows.front().cases.empty());
  constexpr double kMarked = 42.25;
  review.pareto->groups.front().metrics[Metric::time_to_distance_s] = kMarked;
  review.sensitivity->rows.front().cases.front().objective = kMarked;
  const Study& study = run().study;
  const SweepResult& result = run().result;

  const nlohmann::json j = nlohmann::json::parse(results_json(study, result, review));
  EXPECT_EQ(j["pareto"]["front"][0]["metrics"]["time_to_distance_s"], kMarked);
  EXPECT_EQ(j["sensitivity"]["designs"][0]["cases"][0]["objective"], kMarked);

  const std::string csv = pareto_csv(study, *review.pareto);
  const std::string first_row = csv.substr(csv.find('\n') + 1);
  EXPECT_NE(first_row.substr(0, first_row.find('\n')).find(",42.25,"), std::string::npos) << csv;

  const PlotPlan plan = plan_plots(study, result, review);
  const auto& scatter = plan.data["plots"][2];
  ASSERT_EQ(scatter["kind"], "scatter");
  EXPECT_EQ(scatter["sets"][1]["style"], "front");
  EXPECT_EQ(scatter["sets"][1]["x"][0], kMarked);

  const std::string md = report_markdown(study, result, review);
  const std::string pareto_part = md.substr(position(md, "## Pareto front"));
  EXPECT_NE(pareto_part.find("| 42.25 |"), std::string::npos) << pareto_part;
  const std::string sensitivity_part = md.substr(position(md, "## Sensitivity"));
  EXPECT_NE(sensitivity_part.find("| 42.25 (#"), std::string::npos) << sensitivity_part;
}

TEST(ReviewFiles, PlotDataHasUnitsOnEveryAxisAndConsistentShapes) {
  const DesignReview& review = run().review;
  const PlotPlan plan = plan_plots(run().study, run().result, review);
  ASSERT_EQ(plan.images.size(), 4u);
  EXPECT_TRUE(plan.skipped.empty());
  const auto& plots = plan.data["plots"];
  ASSERT_EQ(plots.size(), 4u);
  for (const auto& p : plots) {
    for (const char* axis : {"x_label", "y_label"}) {
      const std::string label = p[axis].get<std::string>();
      EXPECT_NE(label.find(" ("), std::string::npos) << axis << " without a unit: " << label;
    }
  }
  EXPECT_EQ(plots[0]["y_label"], "speed (mph)");
  EXPECT_EQ(plots[1]["y_label"], "distance (ft)");
  for (const auto& s : plots[1]["series"]) {
    ASSERT_EQ(s["x"].size(), s["y"].size());
    EXPECT_EQ(s["x"][0], 0.0);
    EXPECT_EQ(s["y"][0], 0.0);
    EXPECT_NEAR(s["mark"]["y"].get<double>(), 16.0, 1e-9);
  }
  EXPECT_EQ(plots[2]["kind"], "scatter");
  EXPECT_EQ(plots[2]["x_label"], "time to 16 ft (s), lower is better");
  const auto& heat = plots[3];
  EXPECT_EQ(heat["kind"], "heatmap");
  ASSERT_EQ(heat["z"].size(), heat["y"].size());
  for (const auto& row : heat["z"]) EXPECT_EQ(row.size(), heat["x"].size());
}

}  // namespace
}  // namespace drivesweep
