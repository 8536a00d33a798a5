// A parameter the logs cannot identify is held at the design file's value and the others are
// fitted again with it held (held_refit.hpp): on synthetic logs of a robot that is never
// traction-limited, where only a lower bound of mu shows, the values reported are one fit of the
// logs whose residuals are the written design's, recomputed here from its exact motion.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_report.hpp"
#include "drivesweep/fit/held_refit.hpp"
#include "support/synthetic_sprint_log.hpp"

namespace drivesweep {
namespace {

using test::Truth;

const std::vector<std::string> kSpecFree{"friction_coefficient", "speed_factor",
                                         "drivetrain_efficiency"};
constexpr double kNoiseMS = 0.01;
constexpr double kLogEndS = 3.0;
constexpr double kRateHz = 100.0;
constexpr unsigned kSeed = 9;

// A robot whose stall torque is well under mu m g K at mu = 1: its wheels never slip.
Truth never_slipping() {
  Truth truth;
  truth.design.current_limit_a = 20.0;
  return truth;
}

FitLog logged_speed(const Truth& truth, double start_s, double sd) {
  return test::synthetic_log(truth, start_s, kLogEndS, kRateHz,
                             {{LoggedQuantity::speed, "speed", sd}}, kSeed);
}

struct Fitted {
  FitProblem problem;
  FitOutcome outcome;
};

// The fit of the never-slipping robot's log from a design file that says mu = design_mu and
// guesses s and eta 10 % low.
Fitted fit_from(double design_mu) {
  const Truth truth = never_slipping();
  Design file = truth.design;
  file.friction_coefficient = design_mu;
  file.speed_factor *= 0.9;
  file.drivetrain_efficiency *= 0.9;
  Fitted f{FitProblem(file, truth.settings, test::free_parameters(kSpecFree),
                      {logged_speed(truth, 0.2, kNoiseMS)}, std::nullopt),
           {}};
  fit_and_judge(f.problem, f.outcome);
  return f;
}

// The RMS of the logged speed less the written design's exact motion, sampled by the same
// generator without noise at the same times, the throttle opening at the fitted offset.
double rms_against_written_design(const Fitted& f) {
  const std::vector<double> x = f.outcome.written_x(f.problem);
  Truth written = never_slipping();
  written.design.friction_coefficient = x[0];
  written.design.speed_factor = x[1];
  written.design.drivetrain_efficiency = x[2];
  const FitLog model = logged_speed(written, x[3], 0.0);
  const std::vector<double>& logged = f.problem.logs()[0].channels[0].values;
  const std::vector<double>& predicted = model.channels[0].values;
  EXPECT_EQ(logged.size(), predicted.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < logged.size(); ++i) {
    sum += (logged[i] - predicted[i]) * (logged[i] - predicted[i]);
  }
  return std::sqrt(sum / static_cast<double>(logged.size()));
}

bool has_warning(const FitOutcome& o, const std::string& text) {
  for (const std::string& w : o.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(HeldRefit, MuHeldAtAValueTheLogsAllowLeavesSAndEtaAtTheTruth) {
  const Fitted f = fit_from(1.0);  // the truth's mu: never traction-limited
  const FitOutcome& o = f.outcome;
  ASSERT_EQ(o.not_identifiable, (std::vector<std::size_t>{0}));
  ASSERT_TRUE(o.held_refit.has_value());
  EXPECT_TRUE(has_warning(o, "friction_coefficient is not identifiable"));
  EXPECT_FALSE(has_warning(o, "makes the fit worse"));
  const Design truth = never_slipping().design;
  EXPECT_NEAR(o.fit.x[1], truth.speed_factor, 0.02 * truth.speed_factor);
  EXPECT_NEAR(o.fit.x[2], truth.drivetrain_efficiency, 0.02 * truth.drivetrain_efficiency);
  EXPECT_EQ(o.written_x(f.problem)[0], 1.0);
  EXPECT_TRUE(std::isinf(o.stats.standard_error[0]));
  EXPECT_TRUE(std::isfinite(o.stats.standard_error[1]));
  // The residuals reported are the written design's, and at the noise's level.
  ASSERT_EQ(o.stats.channels.size(), 1U);
  EXPECT_NEAR(o.stats.channels[0].rmse, rms_against_written_design(f),
              1e-9 * o.stats.channels[0].rmse);
  EXPECT_NEAR(o.stats.channels[0].rmse, kNoiseMS, 0.2 * kNoiseMS);
}

TEST(HeldRefit, MuHeldAtAValueTheLogsRuleOutIsWarnedAndItsResidualsAreTheWrittenDesigns) {
  // mu = 0.3: the written design would slip at launch, which the logs do not show.
  const Fitted f = fit_from(0.3);
  const FitOutcome& o = f.outcome;
  ASSERT_EQ(o.not_identifiable, (std::vector<std::size_t>{0}));
  ASSERT_TRUE(o.held_refit.has_value());
  EXPECT_GT(o.held_refit->held_sum_of_squares, o.held_refit->all_free_sum_of_squares);
  EXPECT_TRUE(has_warning(o,
                          "holding friction_coefficient at the design file's value makes the "
                          "fit worse than the logs' noise explains"))
      << ::testing::PrintToString(o.warnings);
  EXPECT_EQ(o.written_x(f.problem)[0], 0.3);
  ASSERT_EQ(o.stats.channels.size(), 1U);
  EXPECT_NEAR(o.stats.channels[0].rmse, rms_against_written_design(f),
              1e-9 * o.stats.channels[0].rmse);
  EXPECT_GT(o.stats.channels[0].rmse, 3.0 * kNoiseMS);
}

TEST(HeldRefit, AHeldValueUnderWhichTheOthersDoNotShowHoldsThemToo) {
  // mu = 0.1: the robot slips all the way, so that s and eta no longer change the motion.
  const Fitted f = fit_from(0.1);
  const FitOutcome& o = f.outcome;
  ASSERT_EQ(o.not_identifiable, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(has_warning(o, "speed_factor is not identifiable"));
  EXPECT_TRUE(has_warning(o, "drivetrain_efficiency is not identifiable"));
  EXPECT_TRUE(has_warning(o, "makes the fit worse"));
  const Design truth = never_slipping().design;
  const std::vector<double> written = o.written_x(f.problem);
  EXPECT_EQ(written[0], 0.1);
  EXPECT_EQ(written[1], 0.9 * truth.speed_factor);
  EXPECT_EQ(written[2], 0.9 * truth.drivetrain_efficiency);
  EXPECT_NEAR(o.stats.channels[0].rmse, rms_against_written_design(f),
              1e-9 * o.stats.channels[0].rmse);
}

TEST(HeldRefit, AnIdentifiableFitIsNotRefitted) {
  Truth truth;  // the default robot slips at launch: mu shows
  FitProblem problem(truth.design, truth.settings, test::free_parameters(kSpecFree),
                     {logged_speed(truth, 0.2, kNoiseMS)}, std::nullopt);
  FitOutcome o;
  fit_and_judge(problem, o);
  EXPECT_TRUE(o.not_identifiable.empty());
  EXPECT_FALSE(o.held_refit.has_value());
  EXPECT_EQ(o.warnings, std::vector<std::string>{});
}

// Chi-square's 99th percentiles, from a table (Abramowitz and Stegun, table 26.8): the
// Wilson-Hilferty form is within 1 %.
TEST(HeldRefit, TheLimitIsChiSquaresNinetyNinthPercentile) {
  EXPECT_NEAR(held_worse_limit(1), 6.635, 0.01 * 6.635);
  EXPECT_NEAR(held_worse_limit(2), 9.210, 0.01 * 9.210);
  EXPECT_NEAR(held_worse_limit(3), 11.345, 0.01 * 11.345);
  EXPECT_NEAR(held_worse_limit(10), 23.209, 0.01 * 23.209);
}

}  // namespace
}  // namespace drivesweep
