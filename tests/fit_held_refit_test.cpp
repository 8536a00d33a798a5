// A parameter the logs cannot identify is held at the design file's value and the others are
// fitted again with it held (held_refit.hpp): on synthetic logs of a robot that is never
// traction-limited, where only a lower bound of mu shows, the values reported are one fit of the
// logs whose residuals are the written design's, recomputed here from its exact motion.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_report.hpp"
#include "drivesweep/fit/fit_statistics.hpp"
#include "drivesweep/fit/held_refit.hpp"
#include "drivesweep/fit/least_squares.hpp"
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

// One synthetic log of a robot: when its throttle opens, its noise's seed, and its columns.
struct LogSpec {
  double start_s;
  unsigned seed;
  std::vector<test::Logged> columns;
};

const std::vector<LogSpec> kOneSpeedLog{{0.2, kSeed, {{LoggedQuantity::speed, "speed", kNoiseMS}}}};

// The log of `truth` as `spec` says, the throttle opening at start_s; without noise the same
// sample times (the generator draws the noise all the same).
FitLog log_of(const Truth& truth, const LogSpec& spec, double start_s, bool noisy) {
  std::vector<test::Logged> columns = spec.columns;
  for (test::Logged& c : columns) c.sd = noisy ? c.sd : 0.0;
  return test::synthetic_log(truth, start_s, kLogEndS, kRateHz, columns, spec.seed);
}

struct Fitted {
  FitProblem problem;
  FitOutcome outcome;
};

// The never-slipping robot's logs, and a design file that says mu = design_mu and guesses s and
// eta 10 % low.
FitProblem problem_from(double design_mu, const std::vector<LogSpec>& logs,
                        const std::vector<std::string>& free = kSpecFree) {
  const Truth truth = never_slipping();
  Design file = truth.design;
  file.friction_coefficient = design_mu;
  file.speed_factor *= 0.9;
  file.drivetrain_efficiency *= 0.9;
  std::vector<FitLog> logged;
  for (const LogSpec& spec : logs) logged.push_back(log_of(truth, spec, spec.start_s, true));
  return {file, truth.settings, test::free_parameters(free), std::move(logged), std::nullopt};
}

Fitted fit_from(double design_mu, const std::vector<LogSpec>& logs = kOneSpeedLog,
                const FitControl& control = {}, const std::vector<std::string>& free = kSpecFree) {
  Fitted f{problem_from(design_mu, logs, free), {}};
  fit_and_judge(f.problem, f.outcome, control);
  return f;
}

// The RMS of log l's channel c less the written design's exact motion there, the throttle
// opening at the fitted offset (mu, s and eta the first entries of x; any other free parameter
// is one the spec model does not read).
double rms_against_written_design(const Fitted& f, const std::vector<LogSpec>& logs,
                                  std::size_t l = 0, std::size_t c = 0) {
  const std::vector<double> x = f.outcome.written_x(f.problem);
  Truth written = never_slipping();
  written.design.friction_coefficient = x[0];
  written.design.speed_factor = x[1];
  written.design.drivetrain_efficiency = x[2];
  const FitLog model = log_of(written, logs[l], x[f.problem.free().size() + l], false);
  const std::vector<double>& logged = f.problem.logs()[l].channels[c].values;
  const std::vector<double>& predicted = model.channels[c].values;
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
  EXPECT_TRUE(std::isinf(o.stats.standard_error[0]));
  EXPECT_TRUE(std::isfinite(o.stats.standard_error[1]));
  // The residuals reported are the written design's, and at the noise's level.
  ASSERT_EQ(o.stats.channels.size(), 1U);
  EXPECT_NEAR(o.stats.channels[0].rmse, rms_against_written_design(f, kOneSpeedLog),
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
  EXPECT_NEAR(o.stats.channels[0].rmse, rms_against_written_design(f, kOneSpeedLog),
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
  EXPECT_NEAR(o.stats.channels[0].rmse, rms_against_written_design(f, kOneSpeedLog),
              1e-9 * o.stats.channels[0].rmse);
}

// A parameter the spec model does not read (the pack's resistance) is held whatever mu's fit
// says: it sits between mu, s, eta and the two logs' offsets in x.
TEST(HeldRefit, TwoLogsOfTwoColumnsEachAreRefittedEachWithItsOffset) {
  const std::vector<test::Logged> columns{{LoggedQuantity::speed, "speed", kNoiseMS},
                                          {LoggedQuantity::motor_speed, "motor", 1.0}};
  const std::vector<LogSpec> logs{{0.2, 9, columns}, {0.5, 10, columns}};
  std::vector<std::string> free = kSpecFree;
  free.emplace_back("battery_resistance_ohm");
  const Fitted f = fit_from(1.0, logs, {}, free);
  const FitOutcome& o = f.outcome;
  ASSERT_TRUE(std::find(o.not_identifiable.begin(), o.not_identifiable.end(), 3) !=
              o.not_identifiable.end())
      << ::testing::PrintToString(o.not_identifiable);
  EXPECT_TRUE(has_warning(o, "battery_resistance_ohm is not identifiable"));
  for (std::size_t l = 0; l < logs.size(); ++l) {
    const std::size_t offset = free.size() + l;
    ASSERT_TRUE(std::isfinite(o.stats.standard_error[offset]));
    EXPECT_NEAR(o.fit.x[offset], logs[l].start_s, 3.0 * o.stats.standard_error[offset]);
  }
  ASSERT_EQ(o.stats.channels.size(), 4U);
  for (const ChannelFit& c : o.stats.channels) {
    EXPECT_NEAR(c.rmse, rms_against_written_design(f, logs, c.log, c.channel), 1e-9 * c.rmse)
        << "log " << c.log << " channel " << c.channel;
    // The weights the problem is left with are those the reported residuals were divided by.
    EXPECT_EQ(c.weight, f.problem.weight(c.log, c.channel));
  }
}

// The number of evaluations the all-free fit makes, from a fit of the same problem alone.
int all_free_evaluations(double design_mu) {
  FitProblem problem = problem_from(design_mu, kOneSpeedLog);
  return fit_least_squares(problem, LeastSquaresSettings{}).evaluations;
}

TEST(HeldRefit, AStopDuringTheRefitInterruptsTheFit) {
  const int all_free = all_free_evaluations(1.0);
  std::atomic<bool> stop{false};
  FitControl control;
  control.stop = &stop;
  control.progress = [&](const FitProgress& p) {
    if (p.evaluations > all_free + 5) stop = true;
  };
  const Fitted f = fit_from(1.0, kOneSpeedLog, control);
  EXPECT_TRUE(f.outcome.fit.interrupted);
  EXPECT_GT(f.outcome.fit.evaluations, all_free + 5);
  EXPECT_LE(f.outcome.fit.evaluations, all_free + 7);  // within an evaluation of the stop
}

TEST(HeldRefit, TheProgressCountsOnThroughTheRefit) {
  std::vector<FitProgress> heard;
  FitControl control;
  control.progress = [&](const FitProgress& p) { heard.push_back(p); };
  const Fitted f = fit_from(1.0, kOneSpeedLog, control);
  ASSERT_TRUE(f.outcome.held_refit.has_value());
  ASSERT_FALSE(heard.empty());
  const std::size_t starts = LeastSquaresSettings{}.starts;
  for (std::size_t k = 1; k < heard.size(); ++k) {
    EXPECT_EQ(heard[k].evaluations, heard[k - 1].evaluations + 1) << k;
    EXPECT_GE(heard[k].run, heard[k - 1].run) << k;
    EXPECT_LT(heard[k].run, heard[k].runs) << k;
  }
  EXPECT_EQ(heard.front().runs, starts);     // one column: no reweighted run
  EXPECT_EQ(heard.back().runs, 2 * starts);  // the all-free fit's starts, then the refit's
  EXPECT_EQ(heard.back().evaluations, f.outcome.fit.evaluations);
}

TEST(HeldRefit, AnIdentifiableFitIsNotRefitted) {
  Truth truth;  // the default robot slips at launch: mu shows
  FitProblem problem(truth.design, truth.settings, test::free_parameters(kSpecFree),
                     {log_of(truth, kOneSpeedLog[0], 0.2, true)}, std::nullopt);
  FitOutcome o;
  fit_and_judge(problem, o);
  EXPECT_TRUE(o.not_identifiable.empty());
  EXPECT_FALSE(o.held_refit.has_value());
  EXPECT_EQ(o.warnings, std::vector<std::string>{});
}

// Chi-square's 99th percentiles, from a table (Abramowitz and Stegun, table 26.8): the
// Wilson-Hilferty form is within 1 %.
TEST(HeldRefit, TheLimitIsChiSquaresNinetyNinthPercentile) {
  EXPECT_NEAR(chi_square_99th_percentile(1), 6.635, 0.01 * 6.635);
  EXPECT_NEAR(chi_square_99th_percentile(2), 9.210, 0.01 * 9.210);
  EXPECT_NEAR(chi_square_99th_percentile(3), 11.345, 0.01 * 11.345);
  EXPECT_NEAR(chi_square_99th_percentile(10), 23.209, 0.01 * 23.209);
}

}  // namespace
}  // namespace drivesweep
