#pragma once
// What `drivesweep fit` writes: fit.json (the fitted values with their standard errors and
// correlations, each channel's residual statistics, the logs read, the optimiser's run, the
// values at a bound, the warnings), the console summary, fit.md, and the plot data of each log
// against the fitted model and of its residuals (drawn by scripts/plot.py).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/fit/bound_hits.hpp"
#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_statistics.hpp"
#include "drivesweep/fit/least_squares.hpp"

namespace drivesweep {

// What holding the parameters the logs cannot identify cost the fit (held_refit.hpp): the
// weighted sums of squares of the all-free fit and of the written design, both with the all-free
// fit's weights.
struct HeldRefit {
  double all_free_sum_of_squares = 0;
  double held_sum_of_squares = 0;
};

struct FitOutcome {
  std::string design_source;  // the design file as given
  LeastSquaresSettings settings;
  LeastSquaresFit fit;
  FitStatistics stats;
  std::vector<std::string> warnings;          // identifiability, then each log's time-span hint
  std::vector<BoundHit> at_bounds;            // the fit is not to be trusted when there is one
  std::vector<std::size_t> not_identifiable;  // free parameters held at the design's value
  std::optional<HeldRefit> held_refit;        // set when not_identifiable is not empty
  bool accept_bounds = false;                 // --accept-bounds: write the design all the same

  [[nodiscard]] bool trusted() const noexcept { return at_bounds.empty(); }
  [[nodiscard]] bool writes_fitted_design() const noexcept { return trusted() || accept_bounds; }
  [[nodiscard]] bool identifiable(std::size_t i) const noexcept;
  // What fitted-design.json holds: x with the design's value for each parameter the logs
  // cannot identify.
  [[nodiscard]] std::vector<double> written_x(const FitProblem& problem) const;
};

// The PNGs of log i (0-based): the log against the model, and its residuals.
[[nodiscard]] std::string log_plot_file(std::size_t i);
[[nodiscard]] std::string residual_plot_file(std::size_t i);

[[nodiscard]] nlohmann::ordered_json fit_json(const FitProblem& problem, const FitOutcome& o);
[[nodiscard]] std::string fit_summary(const FitProblem& problem, const FitOutcome& o);
// `plots_problem` empty: the PNGs were drawn; else why not (shown in their place).
[[nodiscard]] std::string fit_markdown(const FitProblem& problem, const FitOutcome& o,
                                       const std::string& plots_problem);
// {"study": "fit", "plots": [...]} in scripts/plot.py's "fit" kind.
[[nodiscard]] nlohmann::ordered_json fit_plot_data(const FitProblem& problem, const FitOutcome& o);

}  // namespace drivesweep
