#include "drivesweep/fit/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace drivesweep {
namespace {

// The first step of each offset, and how far before and after the data's guess the seeded
// starts put it.
constexpr double kOffsetStepS = 0.02;
constexpr double kOffsetSpreadBeforeS = 0.2;
constexpr double kOffsetSpreadAfterS = 0.05;
// A channel's noise level is never taken below this share of its scale (an exact log).
constexpr double kNoiseFloorShare = 1e-12;

// A uniform double in [0, 1) from 53 bits of the engine: the same on every standard library.
double uniform01(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11U) * 0x1p-53; }

// The plausible range of a free parameter, inside its bounds.
ValueRange start_range(const FreeParameter& f) {
  ValueRange r{std::max(f.bounds.min, f.info->plausible.min),
               std::min(f.bounds.max, f.info->plausible.max)};
  return r.min < r.max ? r : f.bounds;
}

std::vector<std::vector<double>> starting_points(const FitProblem& p,
                                                 const LeastSquaresSettings& s) {
  const Design& base = p.base();
  const std::vector<double> lo = p.lower(), hi = p.upper();
  const std::size_t nf = p.free().size();
  std::mt19937_64 engine(s.seed);
  std::vector<std::vector<double>> starts;
  for (std::size_t k = 0; k < s.starts; ++k) {
    std::vector<double> x(p.parameter_count());
    for (std::size_t i = 0; i < nf; ++i) {
      const FreeParameter& f = p.free()[i];
      const ValueRange r = start_range(f);
      x[i] = k == 0 ? base.*(f.info->member) : r.min + (r.max - r.min) * uniform01(engine);
    }
    for (std::size_t l = 0; l < p.logs().size(); ++l) {
      const double guess = p.offset_guess(l);
      x[nf + l] = k == 0 ? guess
                         : guess - kOffsetSpreadBeforeS +
                               (kOffsetSpreadBeforeS + kOffsetSpreadAfterS) * uniform01(engine);
    }
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
    starts.push_back(std::move(x));
  }
  return starts;
}

std::vector<double> initial_steps(const FitProblem& p) {
  std::vector<double> step;
  for (const FreeParameter& f : p.free()) {
    const ValueRange r = start_range(f);
    step.push_back(0.1 * (r.max - r.min));
  }
  step.resize(p.parameter_count(), kOffsetStepS);
  return step;
}

// One run of LN_BOBYQA from x; `progress.run` says which, its evaluations count on.
NloptSummary run_from(const FitProblem& p, const LeastSquaresSettings& s, const FitControl& control,
                      FitProgress progress, std::vector<double> x) {
  NloptProblem problem;
  problem.lower = p.lower();
  problem.upper = p.upper();
  problem.initial_step = initial_steps(p);
  problem.objective = [&p, &control, &progress](std::span<const double> v) {
    const double value = weighted_sum_of_squares(p, v);
    ++progress.evaluations;
    if (control.progress) control.progress(progress);
    return value;
  };
  NloptSettings settings;
  settings.algorithm = "LN_BOBYQA";
  settings.max_evaluations = s.max_evaluations_per_start;
  settings.relative_tolerance = s.relative_tolerance;
  settings.seed = s.seed;
  settings.stop = control.stop;
  return run_nlopt(problem, settings, std::move(x));
}

void keep_better(const NloptSummary& run, std::size_t start, LeastSquaresFit& best) {
  best.evaluations += run.evaluations;
  best.interrupted = best.interrupted || run.interrupted;
  if (!run.x.empty() && (best.x.empty() || run.value < best.objective)) {
    best.x = run.x;
    best.objective = run.value;
    best.best_start = start;
    best.termination = run.termination;
  }
}

// Sets each channel's weight to its values' RMS (its scale) or, given x, its RMS residual.
void set_weights(FitProblem& p, const std::vector<double>* x) {
  std::vector<double> predicted;
  if (x != nullptr && !p.predict(*x, predicted)) return;
  for (std::size_t l = 0; l < p.logs().size(); ++l) {
    for (std::size_t c = 0; c < p.logs()[l].channels.size(); ++c) {
      double scale = 0.0, residual = 0.0;
      std::size_t n = 0;
      for (std::size_t i = 0; i < p.samples().size(); ++i) {
        const FitSample& s = p.samples()[i];
        if (s.log != l || s.channel != c) continue;
        scale += s.value * s.value;
        if (x != nullptr) residual += (s.value - predicted[i]) * (s.value - predicted[i]);
        ++n;
      }
      if (n == 0) continue;
      scale = std::sqrt(scale / static_cast<double>(n));
      if (!(scale > 0.0)) scale = 1.0;
      const double noise = std::sqrt(residual / static_cast<double>(n));
      p.set_weight(l, c, x == nullptr ? scale : std::max(noise, kNoiseFloorShare * scale));
    }
  }
}

std::size_t channel_count(const FitProblem& p) {
  std::size_t n = 0;
  for (const FitLog& log : p.logs()) n += log.channels.size();
  return n;
}

}  // namespace

std::size_t fit_run_count(const FitProblem& problem, const LeastSquaresSettings& settings) {
  return settings.starts + (channel_count(problem) > 1 ? 1 : 0);
}

double weighted_sum_of_squares(const FitProblem& problem, std::span<const double> x) {
  thread_local std::vector<double> r;
  if (!problem.residuals(x, r)) return kNloptPenalty;
  double sum = 0.0;
  for (double v : r) sum += v * v;
  return std::isfinite(sum) ? sum : kNloptPenalty;
}

LeastSquaresFit fit_least_squares(FitProblem& problem, const LeastSquaresSettings& settings,
                                  const FitControl& control) {
  set_weights(problem, nullptr);
  LeastSquaresFit best;
  const std::vector<std::vector<double>> starts = starting_points(problem, settings);
  const bool refit = channel_count(problem) > 1;
  const std::size_t runs = fit_run_count(problem, settings);
  for (std::size_t k = 0; k < starts.size() && !best.interrupted; ++k) {
    keep_better(run_from(problem, settings, control, {k, runs, best.evaluations}, starts[k]), k,
                best);
  }
  if (refit && !best.x.empty() && !best.interrupted) {
    set_weights(problem, &best.x);
    const std::size_t start = best.best_start;
    best.objective = weighted_sum_of_squares(problem, best.x);
    const NloptSummary again =
        run_from(problem, settings, control, {starts.size(), runs, best.evaluations}, best.x);
    keep_better(again, start, best);
  }
  return best;
}

}  // namespace drivesweep
