#pragma once
// The least-squares driver of `drivesweep fit`: the sum of the squared weighted residuals
// (fit_problem.hpp) minimised by NLopt's bounded local LN_BOBYQA from several starts, the first
// the design's own values, the others drawn from the seed in each parameter's plausible range,
// so that the same seed gives the same fit. With several channels it fits twice: first each
// channel weighted by its scale, then by its own noise level (the first fit's RMS residual).

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/search/nlopt_runner.hpp"

namespace drivesweep {

struct LeastSquaresSettings {
  unsigned long seed = 1;
  std::size_t starts = 8;
  int max_evaluations_per_start = 4000;
  double relative_tolerance = 1e-13;
};

// What a running fit says after each evaluation of its objective.
struct FitProgress {
  std::size_t run = 0;   // 0-based: a start, or the reweighted refit after them
  std::size_t runs = 0;  // how many runs the fit makes
  int evaluations = 0;   // so far, over every run
};

// How a caller follows and stops a fit.
struct FitControl {
  const std::atomic<bool>* stop = nullptr;           // set: the fit ends within an evaluation
  std::function<void(const FitProgress&)> progress;  // may be empty
};

struct LeastSquaresFit {
  std::vector<double> x;  // the free parameters, then the offsets
  double objective = 0;   // the weighted sum of squares at x
  int evaluations = 0;    // over every start
  std::size_t best_start = 0;
  Termination termination = Termination::failure;  // of the run that gave x
  bool interrupted = false;  // the stop flag ended it: x is the best so far, not a fit
};

// Sets the problem's channel weights. Throws std::invalid_argument when NLopt refuses the run.
[[nodiscard]] LeastSquaresFit fit_least_squares(FitProblem& problem,
                                                const LeastSquaresSettings& settings,
                                                const FitControl& control = {});

// How many runs fit_least_squares makes: a run from each start, and the reweighted refit when
// several channels are logged.
[[nodiscard]] std::size_t fit_run_count(const FitProblem& problem,
                                        const LeastSquaresSettings& settings);

// The weighted sum of squares at x; kNloptPenalty where the design breaks a rule.
[[nodiscard]] double weighted_sum_of_squares(const FitProblem& problem, std::span<const double> x);

}  // namespace drivesweep
