// drivesweep fit's least squares on synthetic logs made here from known parameters: sampled
// from the model's exact solution at irregular times (50-500 Hz) with Gaussian noise and a
// random start, after a stretch at rest; and the spec calculator's own CSV of its template.

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivesweep/fit/fit_log.hpp"
#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_statistics.hpp"
#include "drivesweep/fit/identifiability.hpp"
#include "drivesweep/fit/least_squares.hpp"
#include "drivesweep/io/template_reader.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/report/calculator_csv.hpp"
#include "support/paths.hpp"
#include "support/synthetic_sprint_log.hpp"

namespace drivesweep {
namespace {

using test::free_parameters;
using test::Logged;
using test::synthetic_log;
using test::Truth;

// A start of the sprint in the log, drawn at random (seeded) between 0.1 and 0.8 s.
double random_start(unsigned seed) {
  std::mt19937_64 engine(seed);
  return std::uniform_real_distribution<double>(0.1, 0.8)(engine);
}

// Moves each free parameter of `d` away from its true value, as a design file's guess is.
Design guessed(Design d, const std::vector<std::string>& names, double factor) {
  for (const std::string& n : names) d.*(find_parameter(n)->member) *= factor;
  return d;
}

struct Recovered {
  LeastSquaresFit fit;
  FitStatistics stats;
};

Recovered fit(const Truth& truth, const std::vector<std::string>& names, std::vector<FitLog> logs,
              double guess_factor = 0.9) {
  FitProblem problem(guessed(truth.design, names, guess_factor), truth.settings,
                     free_parameters(names), std::move(logs), std::nullopt);
  Recovered out;
  out.fit = fit_least_squares(problem, LeastSquaresSettings{});
  out.stats = fit_statistics(problem, out.fit.x);
  return out;
}

const std::vector<std::string> kSpecFree{"friction_coefficient", "speed_factor",
                                         "drivetrain_efficiency"};

void expect_recovered(const Truth& truth, const std::vector<std::string>& names, const Recovered& r,
                      double within_share) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double want = truth.design.*(find_parameter(names[i])->member);
    const double got = r.fit.x[i];
    const double se = r.stats.standard_error[i];
    EXPECT_LE(std::fabs(got - want), 3.0 * se) << names[i] << " " << got << " +- " << se;
    EXPECT_LE(std::fabs(got - want), within_share * std::fabs(want)) << names[i] << " " << got;
  }
}

TEST(FitSynthetic, SpecSpeedLogAt100HzWithSmallNoiseRecoversMuSEtaWithin2Percent) {
  Truth truth;
  truth.design.friction_coefficient = 0.9;
  truth.design.speed_factor = 0.8;
  truth.design.drivetrain_efficiency = 0.75;
  const double start = random_start(1);
  const FitLog log =
      synthetic_log(truth, start, 3.0, 100.0, {{LoggedQuantity::speed, "speed_m_s", 0.01}}, 7);
  const Recovered r = fit(truth, kSpecFree, {log});
  expect_recovered(truth, kSpecFree, r, 0.02);
  EXPECT_NEAR(r.fit.x[3], start, 3.0 * r.stats.standard_error[3]);
}

TEST(FitSynthetic, SpecDistanceLogAt50HzWithNoiseIsWithinThreeStandardErrors) {
  Truth truth;
  truth.design.friction_coefficient = 1.1;
  truth.design.speed_factor = 0.9;
  truth.design.drivetrain_efficiency = 0.7;
  const double start = random_start(2);
  const FitLog log =
      synthetic_log(truth, start, 4.0, 50.0, {{LoggedQuantity::distance, "distance_m", 0.05}}, 11);
  const Recovered r = fit(truth, kSpecFree, {log});
  expect_recovered(truth, kSpecFree, r, 0.05);
  EXPECT_NEAR(r.fit.x[3], start, 3.0 * r.stats.standard_error[3]);
}

TEST(FitSynthetic, SpecMotorSpeedLogAt500HzWithLargeNoiseIsWithinThreeStandardErrors) {
  Truth truth;
  const double start = random_start(3);
  const FitLog log = synthetic_log(truth, start, 2.5, 500.0,
                                   {{LoggedQuantity::motor_speed, "motor_speed", 20.0}}, 3);
  const Recovered r = fit(truth, kSpecFree, {log}, 1.1);
  expect_recovered(truth, kSpecFree, r, 0.05);
  EXPECT_NEAR(r.fit.x[3], start, 3.0 * r.stats.standard_error[3]);
}

TEST(FitSynthetic, TwoLogsOfOneRobotAreFittedJointlyEachWithItsOffset) {
  Truth truth;
  truth.design.friction_coefficient = 0.8;
  const double start_a = random_start(4), start_b = random_start(5);
  const FitLog a =
      synthetic_log(truth, start_a, 2.5, 100.0, {{LoggedQuantity::speed, "speed_m_s", 0.02}}, 21);
  const FitLog b =
      synthetic_log(truth, start_b, 3.0, 80.0, {{LoggedQuantity::speed, "speed_m_s", 0.02}}, 22);
  const Recovered r = fit(truth, kSpecFree, {a, b});
  expect_recovered(truth, kSpecFree, r, 0.02);
  EXPECT_NEAR(r.fit.x[3], start_a, 3.0 * r.stats.standard_error[3]);
  EXPECT_NEAR(r.fit.x[4], start_b, 3.0 * r.stats.standard_error[4]);
}

Truth physical_truth() {
  Truth t;
  t.settings.model = DriveModel::physical;
  t.design.motor_resistance_ohm = 0.035;
  t.design.motor_no_load_current_a = 1.8;
  t.design.battery_resistance_ohm = 0.04;
  t.design.current_limit_a = 60.0;
  t.design.friction_coefficient = 0.9;
  t.design.drivetrain_efficiency = 0.8;
  return t;
}

TEST(FitSynthetic, PhysicalLogWithPackCurrentAndVoltageRecoversTheResistances) {
  const Truth truth = physical_truth();
  const std::vector<std::string> free{"friction_coefficient", "drivetrain_efficiency",
                                      "motor_resistance_ohm", "battery_resistance_ohm"};
  const double start = random_start(6);
  const FitLog log = synthetic_log(truth, start, 3.0, 100.0,
                                   {{LoggedQuantity::speed, "speed_m_s", 0.02},
                                    {LoggedQuantity::battery_current, "battery_current_a", 0.5},
                                    {LoggedQuantity::battery_voltage, "battery_voltage_v", 0.02}},
                                   5);
  const Recovered r = fit(truth, free, {log});
  expect_recovered(truth, free, r, 0.02);
  EXPECT_NEAR(r.fit.x[4], start, 3.0 * r.stats.standard_error[4]);
}

TEST(FitEuler, TheSpecCalculatorsOwnCsvOfItsTemplateGivesBackItsMuSEtaTo1e6) {
  const TemplateContents t = read_template(test::reference_path("DrivetrainInputTemplate.txt"));
  ASSERT_EQ(t.settings.method, Method::euler);
  const FitLog log = read_fit_log(test::reference_path("default-design-euler-dt0.02.csv"), {});
  Truth truth{t.design, t.settings};
  const Recovered r = fit(truth, kSpecFree, {log});
  EXPECT_NEAR(r.fit.x[0], 1.0, 1e-6);   // the template's mu
  EXPECT_NEAR(r.fit.x[1], 0.85, 1e-6);  // s
  EXPECT_NEAR(r.fit.x[2], 0.80, 1e-6);  // eta
}

TEST(FitEuler, SimulatesCsvOfTheTemplateGivesBackItsMuSEtaTo1e6) {
  const TemplateContents t = read_template(test::reference_path("DrivetrainInputTemplate.txt"));
  std::ostringstream csv;
  write_calculator_csv(csv, t.design, t.settings);
  const FitLog log = parse_fit_log(csv.str(), "simulate.csv", {});
  const Recovered r = fit(Truth{t.design, t.settings}, kSpecFree, {log}, 1.1);
  EXPECT_NEAR(r.fit.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.fit.x[1], 0.85, 1e-6);
  EXPECT_NEAR(r.fit.x[2], 0.80, 1e-6);
}

bool any_warning_has(const std::vector<std::string>& warnings, const std::string& a,
                     const std::string& b) {
  for (const std::string& w : warnings) {
    if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
  }
  return false;
}

std::vector<std::string> warnings_of(const Truth& truth, const std::vector<std::string>& names,
                                     const FitLog& log) {
  FitProblem problem(truth.design, truth.settings, free_parameters(names), {log}, std::nullopt);
  const LeastSquaresFit f = fit_least_squares(problem, LeastSquaresSettings{});
  return identifiability_warnings(problem, f.x, fit_statistics(problem, f.x));
}

TEST(FitIdentifiability, MuIsWarnedWhenTheRobotIsNeverTractionLimited) {
  Truth truth;
  truth.design.current_limit_a = 20.0;  // stall torque well under mu m g K: no wheel slip
  const FitLog log =
      synthetic_log(truth, 0.2, 3.0, 100.0, {{LoggedQuantity::speed, "speed_m_s", 0.01}}, 9);
  const std::vector<std::string> w = warnings_of(truth, kSpecFree, log);
  EXPECT_TRUE(any_warning_has(w, "friction_coefficient is not identifiable", "traction-limited"))
      << (w.empty() ? "no warning" : w.front());
  EXPECT_TRUE(any_warning_has(w, "friction_coefficient", "a full-throttle launch from rest"));
}

TEST(FitIdentifiability, AnIdentifiableFitHasNoWarning) {
  Truth truth;
  const FitLog log =
      synthetic_log(truth, 0.2, 3.0, 100.0, {{LoggedQuantity::speed, "speed_m_s", 0.01}}, 9);
  EXPECT_EQ(warnings_of(truth, kSpecFree, log), std::vector<std::string>{});
}

TEST(FitIdentifiability, TheTwoResistancesFromSpeedAloneAreWarnedWithTheTestThatSeparatesThem) {
  const Truth truth = physical_truth();
  const FitLog log =
      synthetic_log(truth, 0.3, 3.0, 100.0, {{LoggedQuantity::speed, "speed_m_s", 0.01}}, 4);
  const std::vector<std::string> w =
      warnings_of(truth, {"motor_resistance_ohm", "battery_resistance_ohm"}, log);
  EXPECT_TRUE(any_warning_has(w, "motor_resistance_ohm and battery_resistance_ohm",
                              "battery_voltage_v logged with battery_current_a"))
      << (w.empty() ? "no warning" : w.front());
}

TEST(FitSeed, TheSameSeedGivesTheSameFitAndAnotherSeedOtherStarts) {
  Truth truth;
  const FitLog log =
      synthetic_log(truth, 0.3, 2.0, 60.0, {{LoggedQuantity::speed, "speed_m_s", 0.05}}, 12);
  const auto run = [&](unsigned long seed) {
    FitProblem problem(guessed(truth.design, kSpecFree, 0.9), truth.settings,
                       free_parameters(kSpecFree), {log}, std::nullopt);
    LeastSquaresSettings s;
    s.seed = seed;
    return fit_least_squares(problem, s);
  };
  const LeastSquaresFit a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a.x, b.x);  // bit for bit
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_NE(a.evaluations, c.evaluations);  // other seeded starts
}

}  // namespace
}  // namespace drivesweep
