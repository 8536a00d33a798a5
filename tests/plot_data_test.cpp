// Tests of plan_plots (src/report/plot_data.cpp), the data scripts/plot.py draws. The run and
// its review are built by hand, so that every expected number is written out here: the motion
// groups and their labels from the designs chosen, the time windows from the hand-set times,
// the speed and distance from rest at mu g (eqs. 57-59 in the traction-limited phase), the
// heat-map cells and the Pareto points from the values put in; an uncertain study's boxes from
// the nested-loop brute force over its designs and scenarios (support/robust_brute_force).

#include "drivesweep/report/plot_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/robust_brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using json = nlohmann::ordered_json;
using namespace test::spec_units;
using test::near_rel;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Study& study() {
  static const Study s = test::study_from(R"({"name": "plots",
    "parameters": {"gearbox_reduction": [10, 19], "current_limit_a": [40, 60]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  return s;
}

Candidate candidate(std::size_t rank, const Design& d, double time_s, double top_mph) {
  Candidate c;
  c.rank = rank;
  c.grid_index = rank * 10;
  c.design = d;
  c.metrics[Metric::time_to_distance_s] = time_s;
  c.metrics[Metric::top_speed_mph] = top_mph;
  return c;
}

Design with_gearbox(double g) {
  Design d;
  d.gearbox_reduction = g;
  return d;
}

// Ranks 1, 2 and 4 move alike (only their rear axles differ); rank 3 has another gearbox.
SweepResult four_candidates() {
  Design rear_wheel;
  rear_wheel.rear_wheel_diameter_in = 3.0;
  Design rear_pulley;
  rear_pulley.rear_pulley_teeth = 26;
  SweepResult r;
  r.counts.total = r.counts.feasible = 4;
  r.candidates = {candidate(1, Design{}, 1.234567, 19.6483), candidate(2, rear_wheel, 1.25, 19.6),
                  candidate(3, with_gearbox(15), 1.3, 24.9), candidate(4, rear_pulley, 1.26, 19.6)};
  return r;
}

const json* plot_of(const PlotPlan& plan, const std::string& kind, std::size_t nth = 0) {
  for (const json& p : plan.data["plots"]) {
    if (p["kind"] == kind && nth-- == 0) return &p;
  }
  return nullptr;
}

// --- nothing to plot -------------------------------------------------------------------------

TEST(PlotData, NothingFeasibleSkipsEveryPlotAndSaysWhy) {
  const PlotPlan plan = plan_plots(study(), SweepResult{}, DesignReview{});
  EXPECT_EQ(plan.data["study"], "plots");
  EXPECT_TRUE(plan.data["plots"].empty());
  EXPECT_TRUE(plan.images.empty());
  EXPECT_EQ(plan.skipped,
            (std::vector<std::string>{
                "Speed and distance against time: no feasible design.",
                "Pareto scatter: the study lists no Pareto metrics (report.pareto).",
                "Heat map: it needs two swept parameters with a feasible design between them."}));
}

// --- speed and distance against time ----------------------------------------------------------

TEST(PlotData, DesignsThatMoveAlikeShareALineLabelledWithTheirRanks) {
  const PlotPlan plan = plan_plots(study(), four_candidates(), DesignReview{});
  const json* speed = plot_of(plan, "lines", 0);
  const json* distance = plot_of(plan, "lines", 1);
  ASSERT_NE(speed, nullptr);
  ASSERT_NE(distance, nullptr);
  EXPECT_EQ((*speed)["file"], "speed_time.png");
  EXPECT_EQ((*distance)["file"], "distance_time.png");
  // Every ranked design is drawn, four designs on two lines.
  EXPECT_EQ((*speed)["title"], "Speed against time: the 4 ranked designs (2 motions)");
  ASSERT_EQ((*speed)["series"].size(), 2u);
  ASSERT_EQ((*distance)["series"].size(), 2u);
  // Times to 5 significant digits, the distance to 4, the top speed to 3.
  EXPECT_EQ((*speed)["series"][0]["label"], "#1, #2, #4: 1.2346 s to 16 ft, top 19.6 mph");
  EXPECT_EQ((*speed)["series"][1]["label"], "#3: 1.3 s to 16 ft, top 24.9 mph");
  EXPECT_EQ((*speed)["series"][0]["highlight"], true);
  EXPECT_EQ((*speed)["series"][1]["highlight"], false);
  EXPECT_EQ((*distance)["series"][0]["label"], (*speed)["series"][0]["label"]);
}

TEST(PlotData, ThreeConsecutiveRanksAreWrittenAsARange) {
  SweepResult r = four_candidates();
  std::swap(r.candidates[2].design, r.candidates[3].design);  // rank 3 now moves like rank 1
  const PlotPlan plan = plan_plots(study(), r, DesignReview{});
  const json* speed = plot_of(plan, "lines");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ((*speed)["series"][0]["label"], "#1-#3: 1.2346 s to 16 ft, top 19.6 mph");
  EXPECT_EQ((*speed)["series"][1]["label"], "#4: 1.26 s to 16 ft, top 19.6 mph");
}

TEST(PlotData, AtMostEightMotionsAreDrawn) {
  SweepResult r;
  for (std::size_t i = 0; i < 10; ++i) {
    r.candidates.push_back(candidate(i + 1, with_gearbox(10.0 + static_cast<double>(i)),
                                     1.0 + 0.01 * static_cast<double>(i), 20));
  }
  const PlotPlan plan = plan_plots(study(), r, DesignReview{});
  const json* speed = plot_of(plan, "lines");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ((*speed)["series"].size(), 8u);
  EXPECT_EQ((*speed)["series"][7]["label"], "#8: 1.07 s to 16 ft, top 20 mph");
  EXPECT_EQ((*speed)["title"], "Speed against time: the best 8 motions of the 10 ranked designs");
}

// The titles count in words that agree: one design is "the ranked design" (it was "the best 1
// motions of the 1 ranked designs"), designs that all move alike "one motion".
TEST(PlotData, TheTitlesCountTheDesignsGrammatically) {
  SweepResult one;
  one.candidates = {candidate(1, Design{}, 1.2, 19.6)};
  EXPECT_EQ((*plot_of(plan_plots(study(), one, DesignReview{}), "lines"))["title"],
            "Speed against time: the ranked design");
  SweepResult alike = four_candidates();
  alike.candidates[2].design = Design{};  // every design moves as Table 5's
  EXPECT_EQ((*plot_of(plan_plots(study(), alike, DesignReview{}), "lines", 1))["title"],
            "Distance against time: the 4 ranked designs (one motion)");
  SweepResult distinct;
  distinct.candidates = {candidate(1, Design{}, 1.2, 19.6),
                         candidate(2, with_gearbox(15), 1.3, 25)};
  EXPECT_EQ((*plot_of(plan_plots(study(), distinct, DesignReview{}), "lines"))["title"],
            "Speed against time: the 2 ranked designs");
}

// The slowest plotted time is 1.3 s: the speed plot runs to ceil(4 x 1.3) / 2 = 3 s, the
// distance plot to ceil(13 x 1.3) / 10 = 1.7 s, each in 300 steps of the exact motion.
TEST(PlotData, TheWindowsScaleWithTheSlowestTimeToTheDistance) {
  const PlotPlan plan = plan_plots(study(), four_candidates(), DesignReview{});
  const json& speed = (*plot_of(plan, "lines", 0))["series"][0];
  const json& distance = (*plot_of(plan, "lines", 1))["series"][0];
  for (const auto& [series, end_s] : {std::pair{&speed, 3.0}, std::pair{&distance, 1.7}}) {
    SCOPED_TRACE(end_s);
    const json& t = (*series)["x"];
    ASSERT_EQ(t.size(), (*series)["y"].size());
    ASSERT_GE(t.size(), 300u);
    EXPECT_EQ(t[0], 0.0);
    EXPECT_TRUE(near_rel(t[1].get<double>(), end_s / 300, 1e-5));
    EXPECT_LE(t.back().get<double>(), end_s * (1 + 1e-5));
    EXPECT_GE(t.back().get<double>(), end_s * (1 - 1.5 / 300));
  }
  // Where each line reaches 16 ft, and the objective's distance as a dashed line.
  EXPECT_EQ(distance["mark"]["x"], 1.23457);  // 6 significant digits
  EXPECT_EQ(distance["mark"]["y"], 16.0);
  const json& plot = *plot_of(plan, "lines", 1);
  EXPECT_TRUE(near_rel(plot["hline"]["y"].get<double>(), 16.0, 1e-15));
  EXPECT_EQ(plot["hline"]["label"], "16 ft (the objective)");
}

// Both plots mark where each line covers the objective's distance: the speed plot at the speed
// the line has then. Here the (hand-set) times fall in Table 5's traction-limited phase, where
// v = mu g t exactly: 9.80665 m/s^2 x 0.2 s = 1.96133 m/s = 4.38735 mph.
TEST(PlotData, TheSpeedAndDistancePlotsMarkTheObjectivesDistance) {
  SweepResult r;
  r.candidates = {candidate(1, Design{}, 0.2, 19.6), candidate(2, with_gearbox(15), 0.25, 25)};
  const PlotPlan plan = plan_plots(study(), r, DesignReview{});
  const json& speed = *plot_of(plan, "lines", 0);
  const json& distance = *plot_of(plan, "lines", 1);
  EXPECT_EQ(speed["series"][0]["mark"]["x"], 0.2);
  EXPECT_TRUE(near_rel(speed["series"][0]["mark"]["y"].get<double>(), 0.2 * kG / kMph, 1e-5))
      << speed["series"][0]["mark"];
  EXPECT_EQ(speed["series"][1]["mark"]["x"], 0.25);
  EXPECT_EQ(speed["mark_label"], "dots: where each line has covered 16 ft");
  EXPECT_EQ(distance["series"][0]["mark"], json({{"x", 0.2}, {"y", 16.0}}));
  EXPECT_EQ(distance["series"][1]["mark"], json({{"x", 0.25}, {"y", 16.0}}));
  EXPECT_EQ(distance["zoom"], true);
  EXPECT_FALSE(speed.contains("zoom"));
}

// Table 5 starts traction-limited (stall torque 0.4365 N m above the traction limit
// mu m g K = 0.1672 N m): it accelerates at mu g until the motor line meets the cap, at
// omega = omega_NL (1 - tau_limit / tau_0), v = K omega (eqs. 57-59, 74-75).
TEST(PlotData, SpeedAndDistanceFromRestAreThoseOfTheModelInMphAndFeet) {
  const double k = 2.5 / 2 * kIn / (19.0 * 20.0 / 30.0);
  const double tau0 = 80.0 * 60.0 / (2 * kPi * 1400.0) * 0.80;
  const double w_nl = 1400.0 * 22.2 * 0.85 * 2 * kPi / 60.0;
  const double tau_limit = 1.0 * 30.0 / 2 * kLb * kG * k;
  const double t_knee = k * w_nl * (1 - tau_limit / tau0) / (1.0 * kG);
  ASSERT_GT(t_knee, 0.3);
  const PlotPlan plan = plan_plots(study(), four_candidates(), DesignReview{});
  const json& speed = (*plot_of(plan, "lines", 0))["series"][0];
  const json& distance = (*plot_of(plan, "lines", 1))["series"][0];
  std::size_t checked = 0;
  for (std::size_t i = 1; i < speed["x"].size() && speed["x"][i].get<double>() < t_knee; ++i) {
    const double t = speed["x"][i].get<double>();
    EXPECT_TRUE(near_rel(speed["y"][i].get<double>(), kG * t / kMph, 2e-5)) << "t " << t;
    ++checked;
  }
  for (std::size_t i = 1; i < distance["x"].size() && distance["x"][i].get<double>() < t_knee;
       ++i) {
    const double t = distance["x"][i].get<double>();
    EXPECT_TRUE(near_rel(distance["y"][i].get<double>(), 0.5 * kG * t * t / kFt, 2e-5))
        << "t " << t;
  }
  EXPECT_GT(checked, 20u);
}

// --- the heat map ------------------------------------------------------------------------------

DesignReview review_with_heat_map() {
  DesignReview review;
  HeatMap h;
  h.x = find_parameter("gearbox_reduction");
  h.y = find_parameter("current_limit_a");
  h.x_values = {10, 19};
  h.y_values = {40, 60};
  h.best = {1.2345678, kNaN, 1.5, std::numeric_limits<double>::infinity()};
  h.x_spread = 0.25;
  h.y_spread = 0.125;
  h.why = "the pair whose best objective varies most";
  review.heat_map = h;
  return review;
}

TEST(PlotData, HeatMapCellsAreTheBestObjectivesRowByRowWithNullWhereUnknown) {
  const PlotPlan plan = plan_plots(study(), four_candidates(), review_with_heat_map());
  const json* heat = plot_of(plan, "heatmap");
  ASSERT_NE(heat, nullptr);
  EXPECT_EQ((*heat)["file"], "objective_heatmap.png");
  EXPECT_EQ((*heat)["x"], json({10.0, 19.0}));
  EXPECT_EQ((*heat)["y"], json({40.0, 60.0}));
  ASSERT_EQ((*heat)["z"].size(), 2u);
  EXPECT_EQ((*heat)["z"][0], json({1.23457, nullptr}));
  EXPECT_EQ((*heat)["z"][1], json({1.5, nullptr}));
  EXPECT_EQ((*heat)["title"], "Best time to 16 ft by gearbox reduction and current limit");
  EXPECT_EQ((*heat)["x_label"], "gearbox reduction (dimensionless)");
  EXPECT_EQ((*heat)["y_label"], "current limit (A)");
  EXPECT_EQ((*heat)["z_label"], "best time to 16 ft (s), lower is better");
  EXPECT_EQ((*heat)["better"], "lower");
  // The rank-1 design (Table 5: 19:1, 80 A) is marked.
  EXPECT_EQ((*heat)["mark"], json({{"x", 19.0}, {"y", 80.0}, {"label", "#1"}}));
  ASSERT_FALSE(plan.images.empty());
  EXPECT_NE(plan.images.back().caption.find("gearbox_reduction moves the best objective by 0.25 s"),
            std::string::npos)
      << plan.images.back().caption;
}

// --- the Pareto scatter ------------------------------------------------------------------------

ParetoGroup group(double time_s, double top_mph, double accel_g) {
  ParetoGroup g;
  g.metrics[Metric::time_to_distance_s] = time_s;
  g.metrics[Metric::top_speed_mph] = top_mph;
  g.metrics[Metric::max_accel_g] = accel_g;
  return g;
}

FeasibleSample::Entry sampled(double time_s, double top_mph, double accel_g) {
  FeasibleSample::Entry e;
  e.metrics = group(time_s, top_mph, accel_g).metrics;
  return e;
}

DesignReview review_with_front(std::vector<ParetoMetric> metrics) {
  DesignReview review;
  ParetoFront f;
  f.metrics = std::move(metrics);
  f.groups = {group(1.2, 18, 0.9), group(1.3, 22, 0.9), group(1.5, 26, 0.9)};
  f.knee = 1;
  review.pareto = f;
  review.sample = {sampled(1.2, 18, 0.9), sampled(1.4, 20, 0.9), sampled(1.6, 21, 0.9)};
  for (const Candidate& c : four_candidates().candidates) review.ranked_values.push_back(c.metrics);
  return review;
}

TEST(PlotData, TheParetoScatterShowsTheFrontTheSampleTheChosenDesignAndTheKnee) {
  const PlotPlan plan = plan_plots(
      study(), four_candidates(),
      review_with_front({{Metric::time_to_distance_s, false}, {Metric::top_speed_mph, true}}));
  const json* scatter = plot_of(plan, "scatter");
  ASSERT_NE(scatter, nullptr);
  EXPECT_EQ((*scatter)["x_label"], "time to 16 ft (s), lower is better");
  EXPECT_EQ((*scatter)["y_label"], "top speed (mph), higher is better");
  const json& sets = (*scatter)["sets"];
  ASSERT_EQ(sets.size(), 2u);
  // Three sampled of the run's four feasible designs.
  EXPECT_EQ(sets[0]["label"], "a sample of 3 of the 4 feasible designs");
  EXPECT_EQ(sets[0]["x"], json({1.2, 1.4, 1.6}));
  EXPECT_EQ(sets[0]["y"], json({18.0, 20.0, 21.0}));
  EXPECT_EQ(sets[1]["label"], "Pareto front, 3 groups");
  EXPECT_EQ(sets[1]["x"], json({1.2, 1.3, 1.5}));
  EXPECT_EQ(sets[1]["y"], json({18.0, 22.0, 26.0}));
  const json& points = (*scatter)["points"];
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0], json({{"x", 1.23457},
                             {"y", 19.6483},
                             {"label", "#1, the chosen design"},
                             {"style", "chosen"}}));
  EXPECT_EQ(points[1], json({{"x", 1.3}, {"y", 22.0}, {"label", "knee point"}, {"style", "knee"}}));
}

TEST(PlotData, AParetoMetricThatDoesNotVaryIsLeftOffTheAxes) {
  // max_accel_g is 0.9 on every point: the axes are the next two metrics, and the caption
  // says what was left out.
  const PlotPlan plan = plan_plots(study(), four_candidates(),
                                   review_with_front({{Metric::max_accel_g, false},
                                                      {Metric::time_to_distance_s, false},
                                                      {Metric::top_speed_mph, true}}));
  const json* scatter = plot_of(plan, "scatter");
  ASSERT_NE(scatter, nullptr);
  EXPECT_EQ((*scatter)["x_label"], "time to 16 ft (s), lower is better");
  EXPECT_EQ((*scatter)["y_label"], "top speed (mph), higher is better");
  bool found = false;
  for (const PlotImage& image : plan.images) {
    if (image.file != "pareto_front.png") continue;
    found = true;
    EXPECT_NE(image.caption.find("max_accel_g is left out: it is 0.9 g for every feasible design"),
              std::string::npos)
        << image.caption;
  }
  EXPECT_TRUE(found);
}

TEST(PlotData, FewerThanTwoVaryingParetoMetricsSkipTheScatter) {
  // Only the time varies beside the flat max_accel_g: one axis, no scatter.
  const PlotPlan plan = plan_plots(
      study(), four_candidates(),
      review_with_front({{Metric::max_accel_g, false}, {Metric::time_to_distance_s, false}}));
  EXPECT_EQ(plot_of(plan, "scatter"), nullptr);
  EXPECT_NE(std::find(plan.skipped.begin(), plan.skipped.end(),
                      "Pareto scatter: fewer than two Pareto metrics vary over the feasible "
                      "designs."),
            plan.skipped.end());
  EXPECT_EQ(plan.images.size(), 2u);  // the speed and distance plots only
}

// --- the spread across the scenarios of an uncertain study ----------------------------------

// 36 designs, 12 gearboxes by 3 current limits, each across 9 scenarios of mu and eta, ranked by
// the p90: more ranked designs than are boxed.
const Study& uncertain_study() {
  static const Study s = test::study_from(R"({"name": "spread",
    "parameters": {"gearbox_reduction": {"from": 8, "to": 30, "step": 2},
                   "current_limit_a": [40, 60, 80]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16, "statistic": "p90"},
    "uncertainty": {"parameters": {"friction_coefficient": [0.7, 0.9, 1.1],
                                   "drivetrain_efficiency": [0.7, 0.8, 0.9]}},
    "output": {"top": 30}})");
  return s;
}

// A plotted value is the value to 6 significant digits: within half a unit of the 6th digit.
void expect_plotted(const json& got, double want, const char* what) {
  ASSERT_TRUE(got.is_number()) << what;
  EXPECT_TRUE(test::near_rel(got.get<double>(), want, 5e-6)) << what;
}

TEST(PlotData, AnUncertainStudyBoxesEachTopDesignsSpreadAcrossTheScenarios) {
  const Study& study = uncertain_study();
  const test::BruteResult want = test::robust_brute_force(study);
  ASSERT_GT(want.ranked.size(), kMaxBoxedDesigns);
  const SweepResult result = test::sweep(study, true, 2);
  const PlotPlan plan = plan_plots(study, result, DesignReview{});
  ASSERT_EQ(plan.data["plots"].size(), 1u);  // the box plot alone
  const json* box = plot_of(plan, "box");
  ASSERT_NE(box, nullptr);
  EXPECT_EQ((*box)["file"], "robust_spread.png");
  EXPECT_EQ((*box)["statistic_label"], "p90 (ranked by)");
  EXPECT_EQ((*box)["y_label"], "time to 16 ft (s), lower is better");
  const json& boxes = (*box)["boxes"];
  ASSERT_EQ(boxes.size(), kMaxBoxedDesigns);
  for (std::size_t k = 0; k < kMaxBoxedDesigns; ++k) {
    SCOPED_TRACE("rank " + std::to_string(k + 1));
    const json& b = boxes[k];
    const RobustSpread& w = want.ranked[k].spread;
    EXPECT_EQ(b["label"], "#" + std::to_string(k + 1));
    EXPECT_EQ(b["highlight"], k == 0);
    expect_plotted(b["min"], w.min, "min");
    expect_plotted(b["p10"], w.p10, "p10");
    expect_plotted(b["mean"], w.mean, "mean");
    expect_plotted(b["p90"], w.p90, "p90");
    expect_plotted(b["max"], w.max, "max");
    expect_plotted(b["statistic"], w.statistic, "statistic");
    expect_plotted(b["statistic"], w.p90, "the statistic is the p90");
  }
  ASSERT_EQ(plan.images.size(), 1u);
  EXPECT_EQ(plan.images[0].file, "robust_spread.png");
  EXPECT_NE(plan.images[0].caption.find("The box spans p10 to p90 (nearest rank), the whiskers "
                                        "min to max; the dot is the mean and the diamond the p90"),
            std::string::npos)
      << plan.images[0].caption;
  // The nominal plots, left out in one line, and the Pareto scatter of a study without a front.
  ASSERT_EQ(plan.skipped.size(), 2u);
  EXPECT_NE(plan.skipped[0].find("an uncertain study draws its spread across the scenarios and "
                                 "its Pareto front over the statistics only"),
            std::string::npos);
  EXPECT_NE(plan.skipped[1].find("the study lists no Pareto metrics"), std::string::npos);
}

// --- the baseline ----------------------------------------------------------------------------

const Study& study_with_baseline(double gearbox) {
  static std::map<double, Study> studies;
  auto [it, fresh] = studies.try_emplace(gearbox);
  if (fresh) {
    it->second = test::study_from(R"({"name": "plots",
      "parameters": {"gearbox_reduction": [10, 19], "current_limit_a": [40, 60]},
      "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
      "baseline": {"gearbox_reduction": )" +
                                  format_value(gearbox) + R"(, "current_limit_a": 60}})");
  }
  return it->second;
}

// A feasible baseline that ranks third: 1.28 s to 16 ft, 20 mph.
SweepResult with_baseline(SweepResult r) {
  BaselineStanding b;
  b.evaluation.verdict = Verdict::feasible;
  b.evaluation.metrics[Metric::time_to_distance_s] = 1.28;
  b.evaluation.metrics[Metric::top_speed_mph] = 20;
  b.ahead = 2;
  r.baseline = b;
  return r;
}

TEST(PlotData, TheBaselineIsDrawnInTheSpeedDistanceParetoAndHeatMapPlots) {
  const Study& s = study_with_baseline(10);
  const PlotPlan plan = plan_plots(s, with_baseline(four_candidates()), [] {
    DesignReview r =
        review_with_front({{Metric::time_to_distance_s, false}, {Metric::top_speed_mph, true}});
    r.heat_map = review_with_heat_map().heat_map;
    return r;
  }());
  for (std::size_t k : {0u, 1u}) {
    const json& series = (*plot_of(plan, "lines", k))["series"];
    ASSERT_EQ(series.size(), 3u);  // two motions, then the baseline's
    EXPECT_EQ(series[2]["label"], "baseline (rank 3): 1.28 s to 16 ft, top 20 mph");
    EXPECT_EQ(series[2]["baseline"], true);
    EXPECT_EQ(series[2]["mark"]["x"], 1.28);
    // Its line is the baseline design's (10:1 at 60 A), not a ranked one's: at 10:1 the robot
    // is faster than Table 5's 19:1 once past the traction-limited start.
    EXPECT_NE(series[2]["y"], series[0]["y"]);
  }
  const json& points = (*plot_of(plan, "scatter"))["points"];
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(
      points[2],
      json({{"x", 1.28}, {"y", 20.0}, {"label", "baseline (rank 3)"}, {"style", "baseline"}}));
  // 10:1 and 60 A are values of the heat map's axes.
  EXPECT_EQ((*plot_of(plan, "heatmap"))["baseline"],
            json({{"x", 10.0}, {"y", 60.0}, {"label", "baseline (rank 3)"}}));
}

TEST(PlotData, ABaselineOffTheHeatMapsValuesIsNotMarkedOnIt) {
  const PlotPlan plan =
      plan_plots(study_with_baseline(12), with_baseline(four_candidates()), review_with_heat_map());
  EXPECT_FALSE(plot_of(plan, "heatmap")->contains("baseline"));
  EXPECT_EQ((*plot_of(plan, "lines"))["series"].size(), 3u);  // still drawn against time
}

TEST(PlotData, ABaselineThatFailsAGeometricConstraintHasNoMetricsToDraw) {
  SweepResult r = with_baseline(four_candidates());
  r.baseline->evaluation.verdict = Verdict::ride_height;
  const PlotPlan plan = plan_plots(study_with_baseline(10), r, DesignReview{});
  EXPECT_EQ((*plot_of(plan, "lines"))["series"].size(), 2u);
}

}  // namespace
}  // namespace drivesweep
