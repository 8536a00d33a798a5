#include "drivesweep/fit/identifiability.hpp"

#include <algorithm>
#include <cmath>

#include "drivesweep/fit/sprint_prediction.hpp"
#include "drivesweep/io/number_format.hpp"

namespace drivesweep {
namespace {

struct SeparatingTest {
  std::string_view parameter;
  std::string_view test;
};

constexpr SeparatingTest kTests[] = {
    {"friction_coefficient",
     "a full-throttle launch from rest that is traction-limited at the start (the wheels slip: "
     "raise current_limit_a or use a lower gear), or a push against a wall"},
    {"speed_factor", "a sprint long enough to reach top speed (the speed's plateau)"},
    {"drivetrain_efficiency",
     "the motor-limited part of a sprint, between the launch and top speed (how fast the speed "
     "bends over), or phase_current_a logged with the speed"},
    {"motor_resistance_ohm",
     "phase_current_a or battery_current_a logged with battery_voltage_v through the sprint"},
    {"battery_resistance_ohm",
     "battery_voltage_v logged with battery_current_a (the pack's sag is its resistance times "
     "its current)"},
    {"motor_no_load_current_a", "a free-spinning test: the current at top speed, wheels off"},
    {"current_limit_a",
     "phase_current_a logged in the launch, or a launch that is not "
     "traction-limited"},
    {"rolling_resistance_coefficient", "a coast-down: the throttle cut at top speed"},
};

constexpr std::string_view kGenericTest = "a log in which it changes the motion or the currents";

// Whether the fitted robot's launch is traction-limited for at least two sample intervals of
// the logs, the least that shows its slope.
bool traction_limited_long_enough(const FitProblem& problem, std::span<const double> x) {
  double interval = 0.0, span = 0.0;
  for (const FitLog& log : problem.logs()) {
    const double t = log.time_s.back() - log.time_s.front();
    span = std::max(span, t);
    interval = std::max(interval,
                        t / static_cast<double>(std::max<std::size_t>(1, log.time_s.size() - 1)));
  }
  const SprintPrediction model(problem.design_at(x), problem.settings(), span);
  return model.traction_limited_time_s() >= 2.0 * interval;
}

// A free parameter other than i that the logs see move them as i does, or nf when none does.
std::size_t alike_partner(const FitStatistics& stats, std::size_t i, std::size_t nf) {
  for (std::size_t j = 0; j < nf; ++j) {
    if (j != i && std::fabs(stats.column_cosine[i][j]) > kCorrelationLimit) return j;
  }
  return nf;
}

}  // namespace

std::string_view separating_test(std::string_view parameter) noexcept {
  for (const SeparatingTest& t : kTests) {
    if (t.parameter == parameter) return t.test;
  }
  return kGenericTest;
}

Identifiability check_identifiability(const FitProblem& problem, std::span<const double> x,
                                      const FitStatistics& stats) {
  Identifiability result;
  std::vector<std::string>& out = result.warnings;
  const std::size_t nf = problem.free().size();
  const auto named = [&](std::size_t i) { return std::string(problem.free()[i].info->name); };
  for (std::size_t i = 0; i < nf; ++i) {
    const std::string name = named(i);
    const auto not_identifiable = [&](const std::string& why) {
      result.not_identifiable.push_back(i);
      result.reasons.push_back(name + " is not identifiable from these logs: " + why +
                               "; it is separated by " + std::string(separating_test(name)));
      out.push_back(result.reasons.back());
    };
    if (name == "friction_coefficient" && !traction_limited_long_enough(problem, x)) {
      not_identifiable(
          "the fitted robot is never traction-limited in them (mu only sets the launch while "
          "the wheels slip)");
    } else if (!std::isfinite(stats.standard_error[i]) && alike_partner(stats, i, nf) == nf) {
      not_identifiable("they do not depend on it");
    } else if (stats.standard_error[i] > std::fabs(x[i])) {
      out.push_back(name + " is poorly identified: its standard error (" +
                    format_significant(stats.standard_error[i], 3) + ") exceeds its value; " +
                    "it is separated by " + std::string(separating_test(name)));
    }
  }
  for (std::size_t a = 0; a < nf; ++a) {
    for (std::size_t b = a + 1; b < nf; ++b) {
      const bool determined =
          std::isfinite(stats.standard_error[a]) && std::isfinite(stats.standard_error[b]);
      const double r = determined ? stats.correlation[a][b] : stats.column_cosine[a][b];
      if (std::isfinite(r) && std::fabs(r) > kCorrelationLimit) {
        out.push_back(named(a) + " and " + named(b) + " cannot be told apart from these logs " +
                      (determined ? "(correlation " : "(they move the logs alike: cosine ") +
                      format_significant(r, 4) + "); " + named(a) + " is separated by " +
                      std::string(separating_test(named(a))) + "; " + named(b) + " by " +
                      std::string(separating_test(named(b))));
      }
    }
  }
  return result;
}

std::vector<std::string> identifiability_warnings(const FitProblem& problem,
                                                  std::span<const double> x,
                                                  const FitStatistics& stats) {
  return check_identifiability(problem, x, stats).warnings;
}

}  // namespace drivesweep
