#pragma once
// The one boundary to NLopt: a run is described with plain values and
// std::function callbacks, no NLopt type leaks out, an exception thrown by a callback stops the
// run and is rethrown unchanged afterwards, and the caller gets a Summary (Ceres-style).

#include <atomic>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/search/evaluation_budget.hpp"

namespace drivesweep {

// Why a run ended: NLopt's result codes under their own names in lower case.
enum class Termination {
  success,
  stopval_reached,
  ftol_reached,
  xtol_reached,
  maxeval_reached,
  maxtime_reached,
  budget_reached,    // the search's evaluation budget (EvaluationBudget) was spent
  roundoff_limited,  // NLopt's "failure" that still returns a useful point: a flagged success
  forced_stop,       // Ctrl-C (or a callback exception, which is rethrown)
  failure,
  invalid_args,
  out_of_memory,  // the last: kTerminationCount follows it
};
inline constexpr std::size_t kTerminationCount =
    static_cast<std::size_t>(Termination::out_of_memory) + 1;
[[nodiscard]] std::string_view to_string(Termination t) noexcept;

struct NloptSummary {
  Termination termination = Termination::failure;
  int evaluations = 0;       // objective calls NLopt made
  std::string message;       // NLopt's own message for a failure, else empty
  std::vector<double> x;     // the point NLopt returned
  double value = 0;          // the objective NLopt returned for it
  bool interrupted = false;  // stopped because the stop flag was set
  // Any positive NLopt result, or roundoff_limited (flagged()).
  [[nodiscard]] bool succeeded() const noexcept;
  [[nodiscard]] bool flagged() const noexcept {
    return termination == Termination::roundoff_limited;
  }
  // One line: "xtol_reached after 57 evaluations".
  [[nodiscard]] std::string brief_report() const;
};

using NloptFunction = std::function<double(std::span<const double> x)>;

struct NloptProblem {
  std::vector<double> lower, upper;        // finite bounds, lower <= upper
  std::vector<double> initial_step;        // empty: NLopt's default
  NloptFunction objective;                 // minimised; must return finite values
  std::vector<NloptFunction> constraints;  // each <= 0 where met
};

struct NloptSettings {
  std::string algorithm = "LN_COBYLA";
  std::string local_algorithm = "LN_BOBYQA";  // for the algorithms that need one
  int max_evaluations = 2000;                 // NLopt's maxeval when there is no budget
  double relative_tolerance = 1e-10;          // NLopt's xtol_rel and ftol_rel
  unsigned long seed = 1;                     // nlopt::srand before the run
  const std::atomic<bool>* stop = nullptr;    // polled in the objective: forced stop when set
  // Shared by every run of a search: NLopt's maxeval is what is left of it, each objective
  // evaluation spends one, and a run that spends the last ends budget_reached.
  EvaluationBudget* budget = nullptr;
};

// Value given to NLopt in place of a non-finite objective or constraint value, or after a stop
// was requested: NLopt never sees NaN or infinity.
inline constexpr double kNloptPenalty = 1e10;

// Runs one NLopt optimisation from `start` (clamped to the bounds). Throws std::invalid_argument
// naming the algorithm when NLopt refuses the settings (an unknown name, constraints it cannot
// take, too few variables); rethrows the original exception of a callback after the run. With a
// budget already spent it makes no evaluation and ends budget_reached at `start`.
[[nodiscard]] NloptSummary run_nlopt(const NloptProblem& problem, const NloptSettings& settings,
                                     std::vector<double> start);

}  // namespace drivesweep
