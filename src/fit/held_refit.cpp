#include "drivesweep/fit/held_refit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "drivesweep/fit/bound_hits.hpp"
#include "drivesweep/fit/fit_statistics.hpp"
#include "drivesweep/fit/identifiability.hpp"
#include "drivesweep/fit/time_span_hint.hpp"
#include "drivesweep/io/number_format.hpp"

namespace drivesweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNotDetermined = std::numeric_limits<double>::infinity();

bool contains(std::span<const std::size_t> v, std::size_t i) {
  return std::find(v.begin(), v.end(), i) != v.end();
}

// The full problem's index in x of each entry of x of the problem holding `held`.
std::vector<std::size_t> full_indices(const FitProblem& full, std::span<const std::size_t> held) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < full.parameter_count(); ++i) {
    if (!contains(held, i)) out.push_back(i);
  }
  return out;
}

// The refit's x in the full problem's layout: the held entries keep the all-free fit's values.
LeastSquaresFit expanded_fit(const LeastSquaresFit& all_free, const LeastSquaresFit& refit,
                             std::span<const std::size_t> full) {
  LeastSquaresFit out = refit;
  out.x = all_free.x;
  for (std::size_t j = 0; j < full.size(); ++j) out.x[full[j]] = refit.x[j];
  return out;
}

// The refit's statistics in the full problem's layout: a held entry is not determined.
FitStatistics expanded_statistics(const FitStatistics& refit, std::span<const std::size_t> full,
                                  std::size_t n) {
  FitStatistics out;
  out.standard_error.assign(n, kNotDetermined);
  out.sensitivity.assign(n, 0.0);
  out.correlation.assign(n, std::vector<double>(n, kNaN));
  out.column_cosine = out.correlation;
  for (std::size_t a = 0; a < full.size(); ++a) {
    out.standard_error[full[a]] = refit.standard_error[a];
    out.sensitivity[full[a]] = refit.sensitivity[a];
    for (std::size_t b = 0; b < full.size(); ++b) {
      out.correlation[full[a]][full[b]] = refit.correlation[a][b];
      out.column_cosine[full[a]][full[b]] = refit.column_cosine[a][b];
    }
  }
  out.residual_variance = refit.residual_variance;
  out.channels = refit.channels;
  return out;
}

// The all-free fit's hits of the held parameters, and the refit's of the others, in x's order.
std::vector<BoundHit> held_bound_hits(const std::vector<BoundHit>& all_free,
                                      const std::vector<BoundHit>& refit,
                                      std::span<const std::size_t> held,
                                      std::span<const std::size_t> full) {
  std::vector<BoundHit> out;
  for (const BoundHit& h : all_free) {
    if (contains(held, h.parameter)) out.push_back(h);
  }
  for (BoundHit h : refit) {
    h.parameter = full[h.parameter];
    out.push_back(h);
  }
  std::sort(out.begin(), out.end(),
            [](const BoundHit& a, const BoundHit& b) { return a.parameter < b.parameter; });
  return out;
}

// What the fits before a refit have done, for its progress to count on from.
struct DoneBefore {
  std::size_t runs = 0;
  int evaluations = 0;
};

// The control of a refit: its runs and evaluations count on from those made before it.
FitControl continued(const FitControl& control, const DoneBefore& before) {
  FitControl out = control;
  if (control.progress) {
    out.progress = [&control, &before](FitProgress p) {
      p.run += before.runs;
      p.runs += before.runs;
      p.evaluations += before.evaluations;
      control.progress(p);
    };
  }
  return out;
}

// The warning when holding made the fit worse than the logs' noise explains.
std::string held_worse_warning(const FitProblem& problem, const FitOutcome& o,
                               const LeastSquaresFit& all_free) {
  std::string held, values;
  for (std::size_t k = 0; k < o.not_identifiable.size(); ++k) {
    const std::size_t i = o.not_identifiable[k];
    const std::string sep = k == 0 ? "" : ", ";
    held += sep + problem.name(i);
    values += sep + problem.name(i) + " " + format_significant(all_free.x[i], 6);
  }
  const bool one = o.not_identifiable.size() == 1;
  const std::string it = one ? "it" : "them";
  return "holding " + held + " at the design file's " + (one ? "value" : "values") +
         " makes the fit worse than the logs' noise explains (weighted sum of squares " +
         format_significant(o.held_refit->held_sum_of_squares, 6) + ", all free " +
         format_significant(o.held_refit->all_free_sum_of_squares, 6) + "): the logs do not pin " +
         it + " down, but they rule the design file's " + (one ? "value" : "values") +
         " out; give " + it + " " + (one ? "a value" : "values") +
         " they allow there (the all-free fit's " + values + (one ? " is one" : " are one set") +
         "), or log the test that separates " + it;
}

// Holds the parameters the all-free fit could not identify and fits the others again, until
// the refit identifies every one it fits; the outcome is then the refit's.
void hold_and_refit(FitProblem& problem, FitOutcome& o, const FitControl& control,
                    Identifiability all_free_id) {
  const LeastSquaresFit all_free = o.fit;
  const FitStatistics all_free_stats = o.stats;
  std::vector<std::size_t> held = std::move(all_free_id.not_identifiable);
  std::vector<std::string> reasons = std::move(all_free_id.reasons);
  DoneBefore done{fit_run_count(problem, o.settings), all_free.evaluations};
  for (;;) {
    FitProblem reduced = problem.holding(held);
    const LeastSquaresFit refit = fit_least_squares(reduced, o.settings, continued(control, done));
    done.runs += fit_run_count(reduced, o.settings);
    done.evaluations += refit.evaluations;
    if (refit.interrupted) {
      o.fit.interrupted = true;
      o.fit.evaluations = done.evaluations;
      return;
    }
    const std::vector<std::size_t> full = full_indices(problem, held);
    const FitStatistics stats = fit_statistics(reduced, refit.x);
    Identifiability id = check_identifiability(reduced, refit.x, stats);
    if (!id.not_identifiable.empty()) {
      for (const std::size_t j : id.not_identifiable) held.push_back(full[j]);
      reasons.insert(reasons.end(), id.reasons.begin(), id.reasons.end());
      continue;
    }
    std::sort(held.begin(), held.end());
    o.fit = expanded_fit(all_free, refit, full);
    o.fit.evaluations = done.evaluations;
    o.stats = expanded_statistics(stats, full, problem.parameter_count());
    o.at_bounds = held_bound_hits(o.at_bounds, bound_hits(reduced, refit.x), held, full);
    o.not_identifiable = held;
    o.warnings = std::move(reasons);
    o.warnings.insert(o.warnings.end(), id.warnings.begin(), id.warnings.end());
    // Both sums with the all-free fit's weights, still the problem's.
    o.held_refit =
        HeldRefit{all_free.objective, weighted_sum_of_squares(problem, o.written_x(problem))};
    const double worse = o.held_refit->held_sum_of_squares - o.held_refit->all_free_sum_of_squares;
    if (all_free_stats.residual_variance > 0.0 &&
        worse > chi_square_99th_percentile(held.size()) * all_free_stats.residual_variance) {
      o.warnings.push_back(held_worse_warning(problem, o, all_free));
    }
    for (std::size_t l = 0; l < problem.logs().size(); ++l) {
      for (std::size_t c = 0; c < problem.logs()[l].channels.size(); ++c) {
        problem.set_weight(l, c, reduced.weight(l, c));
      }
    }
    return;
  }
}

}  // namespace

void fit_and_judge(FitProblem& problem, FitOutcome& o, const FitControl& control) {
  o.fit = fit_least_squares(problem, o.settings, control);
  if (o.fit.interrupted) return;
  o.stats = fit_statistics(problem, o.fit.x);
  o.at_bounds = bound_hits(problem, o.fit.x);
  Identifiability id = check_identifiability(problem, o.fit.x, o.stats);
  if (id.not_identifiable.empty()) {
    o.warnings = std::move(id.warnings);
  } else {
    hold_and_refit(problem, o, control, std::move(id));
    if (o.fit.interrupted) return;
  }
  for (const FitLog& log : problem.logs()) {
    if (auto hint = time_span_hint(log)) o.warnings.push_back(std::move(*hint));
  }
}

}  // namespace drivesweep
