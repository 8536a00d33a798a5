// What says a fit is not to be trusted, and what keeps a fit's work bounded: the values at a
// bound, the hint for a log in the wrong time unit, the plot data of a long log cut to a bounded
// number of points (its envelope kept), and a fit that stops at once when asked to.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "drivesweep/fit/bound_hits.hpp"
#include "drivesweep/fit/fit_log.hpp"
#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_report.hpp"
#include "drivesweep/fit/least_squares.hpp"
#include "drivesweep/fit/time_span_hint.hpp"
#include "drivesweep/report/plot_decimation.hpp"

namespace drivesweep {
namespace {

std::vector<FreeParameter> spec_free() {
  std::vector<FreeParameter> out;
  for (const char* n : {"friction_coefficient", "speed_factor", "drivetrain_efficiency"}) {
    const ParameterInfo* p = find_parameter(n);
    out.push_back({p, p->hard});
  }
  return out;
}

// A log of `rows` samples 1 ms apart of a speed that rises as 1 - exp(-t) (mph), with a spike of
// 100 mph at row `spike` (none when rows <= spike).
FitLog rising_log(std::size_t rows, std::size_t spike) {
  std::ostringstream text;
  text << std::setprecision(12) << "time_s,speed_mph\n";
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = 1e-3 * static_cast<double>(i);
    text << t << "," << (i == spike ? 100.0 : 20.0 * (1.0 - std::exp(-t))) << "\n";
  }
  return parse_fit_log(text.str(), "rising.csv", LogReadOptions{});
}

FitProblem problem_of(FitLog log) {
  std::vector<FitLog> logs;
  logs.push_back(std::move(log));
  return FitProblem(Design{}, SimulationSettings{}, spec_free(), std::move(logs), std::nullopt);
}

TEST(FitBounds, AValueWithinAMillionthOfItsBoundsWidthIsAtThatBound) {
  const FitProblem p = problem_of(rising_log(50, 50));
  // friction's hard bounds are 0.001 to 100, the factors' 0.001 to 1 (parameters.cpp).
  const ValueRange mu = p.free()[0].bounds, eta = p.free()[2].bounds;
  ASSERT_EQ(mu.min, 1e-3);
  ASSERT_EQ(eta.max, 1.0);
  // mu 0.5e-6 of 99.999 above its lower bound: at it; s inside; eta exactly at its upper.
  std::vector<double> x{1e-3 + 0.5e-6 * (100 - 1e-3), 0.85, 1.0, 0.0};
  std::vector<BoundHit> hits = bound_hits(p, x);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].parameter, 0u);
  EXPECT_FALSE(hits[0].upper);
  EXPECT_EQ(hits[1].parameter, 2u);
  EXPECT_TRUE(hits[1].upper);
  EXPECT_EQ(describe_bound_hit(p, x, hits[1]),
            "drivetrain_efficiency = 1 is at its upper bound (1)");
  // 2e-6 of the width away: not at it.
  x[0] = 1e-3 + 2e-6 * (100 - 1e-3);
  x[2] = 1.0 - 2e-6 * (1.0 - 1e-3);
  EXPECT_TRUE(bound_hits(p, x).empty());
}

TEST(FitTimeSpan, MillisecondsLabelledSecondsAndTheReverseGetAHint) {
  const auto log = [](const std::string& text) {
    return parse_fit_log(text, "l.csv", LogReadOptions{});
  };
  EXPECT_EQ(time_span_hint(log("time_s,speed_mph\n0,0\n14,0.1\n3400,14.6\n")),
            "l.csv: its time_s spans 3400 s, long for a sprint (0.25 to 120 s): if its times are "
            "milliseconds, name the column time_ms");
  EXPECT_EQ(time_span_hint(log("time_ms,speed_mph\n0,0\n0.5,3\n3.4,14.6\n")),
            "l.csv: its time_ms spans 0.0034 s, short for a sprint (0.25 to 120 s): if its times "
            "are seconds, name the column time_s");
  // Ten hours of "seconds": not milliseconds either.
  EXPECT_EQ(time_span_hint(log("time_s,speed_mph\n0,0\n36000000,14.6\n")),
            "l.csv: its time_s spans 3.6e+07 s, long for a sprint (0.25 to 120 s): check the time "
            "column's unit");
  EXPECT_EQ(time_span_hint(log("time_s,speed_mph\n0,0\n3.4,14.6\n")), std::nullopt);
  EXPECT_EQ(time_span_hint(log("time_ms,speed_mph\n0,0\n3400,14.6\n")), std::nullopt);
}

TEST(PlotDecimation, ALongSeriesKeepsAtMostTheBoundItsEnvelopeAndItsOrder) {
  std::vector<double> y(100000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(1e-3 * static_cast<double>(i));
  y[54321] = 50.0;
  y[77777] = -50.0;
  const std::vector<std::size_t> kept = plot_indices(y);
  EXPECT_LE(kept.size(), kMostPlotPoints);
  EXPECT_GE(kept.size(), kMostPlotPoints / 2);
  for (std::size_t k = 1; k < kept.size(); ++k) EXPECT_LT(kept[k - 1], kept[k]);
  EXPECT_NE(std::find(kept.begin(), kept.end(), 54321u), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), 77777u), kept.end());
  EXPECT_EQ(plot_indices(y), kept);  // the same points every time
  // A short series is kept whole.
  EXPECT_EQ(plot_indices(std::vector<double>{3, 1, 2}), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(FitPlotData, ALongLogsSeriesAreBoundedAndTheirSpikeKept) {
  // 200,000 samples (200 s at 1 kHz): every series of the plot data has at most the bound.
  const FitProblem p = problem_of(rising_log(200000, 123456));
  FitOutcome o;
  o.fit.x = {1.0, 0.85, 0.8, 0.0};
  const nlohmann::ordered_json data = fit_plot_data(p, o);
  std::size_t series = 0;
  bool spike = false;
  for (const auto& plot : data["plots"]) {
    for (const auto& panel : plot["panels"]) {
      for (const char* key : {"points", "line"}) {
        if (!panel.contains(key)) continue;
        ++series;
        EXPECT_LE(panel[key]["x"].size(), kMostPlotPoints);
        EXPECT_EQ(panel[key]["x"].size(), panel[key]["y"].size());
      }
      for (const auto& t : panel["points"]["x"]) spike = spike || t.get<double>() == 123.456;
    }
  }
  EXPECT_EQ(series, 3u);  // the log and the model's line; the residuals
  EXPECT_TRUE(spike);
  EXPECT_LT(data.dump().size(), 400000u);  // on all 200,000 samples it was over 8 MB
  // The labels are words with units.
  EXPECT_EQ(data["plots"][0]["panels"][0]["y_label"], "speed (mph)");
  EXPECT_EQ(data["plots"][1]["panels"][0]["y_label"], "speed residual (mph)");
}

TEST(FitInterrupt, AFitAskedToStopStopsAtItsFirstEvaluation) {
  FitProblem p = problem_of(rising_log(500, 500));
  const std::atomic<bool> stop{true};
  std::vector<FitProgress> seen;
  FitControl control;
  control.stop = &stop;
  control.progress = [&seen](const FitProgress& f) { seen.push_back(f); };
  const LeastSquaresFit fit = fit_least_squares(p, LeastSquaresSettings{}, control);
  EXPECT_TRUE(fit.interrupted);
  EXPECT_LE(fit.evaluations, 1);
  ASSERT_LE(seen.size(), 1u);
  for (const FitProgress& f : seen) EXPECT_EQ(f.runs, 8u);  // one log channel: the 8 starts
}

TEST(FitInterrupt, AFitNotAskedToStopReportsEveryEvaluation) {
  FitProblem p = problem_of(rising_log(500, 500));
  std::vector<FitProgress> seen;
  FitControl control;
  control.progress = [&seen](const FitProgress& f) { seen.push_back(f); };
  const LeastSquaresFit fit = fit_least_squares(p, LeastSquaresSettings{}, control);
  EXPECT_FALSE(fit.interrupted);
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(fit.evaluations));
  EXPECT_EQ(seen.back().evaluations, fit.evaluations);
  EXPECT_EQ(seen.back().run, 7u);
}

}  // namespace
}  // namespace drivesweep
