#pragma once
// The batch engine: evaluates every design of a study's grid on N threads, counts what each
// constraint rejects and keeps the best designs. The result does not depend on N.

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/baseline_standing.hpp"
#include "drivesweep/sweep/candidate.hpp"
#include "drivesweep/sweep/counts.hpp"
#include "drivesweep/sweep/grid_readiness.hpp"
#include "drivesweep/sweep/rank_targets.hpp"
#include "drivesweep/sweep/sensitivity.hpp"

namespace drivesweep {

class Evaluator;
class StudyEvaluation;

// The study at its nominal values alone: no scenarios, statistic or probabilities, no baseline.
[[nodiscard]] Study nominal_study(const Study& study);

// Where an uncertain study's ranked designs stand at the nominal values: the place (rank key at
// the nominal values, grid index) of each that is feasible there, and which of the ranked
// designs it is, as `nominal` (the study's Evaluator) judges them.
struct NominalTargets {
  std::vector<RankedIndex> places;
  std::vector<std::size_t> ranked;  // places[i] is that of ranked[ranked[i]]
};
[[nodiscard]] NominalTargets nominal_targets(const Evaluator& nominal,
                                             const std::vector<Candidate>& ranked);
// Gives those designs their nominal rank: ahead[i], the feasible designs counted before
// places[i] at the nominal values, plus one.
void set_nominal_ranks(const NominalTargets& targets, const std::vector<std::uint64_t>& ahead,
                       std::vector<Candidate>& ranked);

// Sees every feasible design of a run (for example a Pareto archive). Each worker thread gets
// its own from SweepOptions::make_observer; after the run they are merged into the first, so
// merge() must give the same state whatever the split of the grid.
class FeasibleObserver {
 public:
  virtual ~FeasibleObserver() = default;
  virtual void observe(std::uint64_t grid_index, const Design& d, const Metrics& m) = 0;
  virtual void merge(FeasibleObserver& other) = 0;
  // The designs it shows at the nominal values too (an uncertain study's Pareto groups), in an
  // order of its own; the run then gives it their metrics there, in that order.
  [[nodiscard]] virtual std::vector<Design> designs_shown_at_nominal() const { return {}; }
  virtual void show_at_nominal(std::vector<Metrics> metrics) { (void)metrics; }
};

inline constexpr std::chrono::milliseconds kProgressInterval{100};

// How far a run has got: the raw designs accounted for; in an uncertain study also the
// (design, scenario) pairs computed, where the time goes, and the pairs the whole run is
// estimated to take (those computed, scaled by the share of the work finished; 0 until a first
// share of the work is).
struct SweepProgress {
  std::uint64_t designs = 0;
  std::uint64_t pairs = 0;
  std::uint64_t pairs_estimated = 0;
};

struct SweepOptions {
  unsigned jobs = 1;
  std::size_t top = 20;
  // Enumerate only what can pass the ride height and wheel-speed match, counting the rest
  // arithmetically (same counts and ranking); false runs every raw design (--no-prune).
  bool prune = true;
  double max_designs = kDefaultMaxDesigns;  // the largest raw grid accepted (--max-designs)
  const std::atomic<bool>* stop = nullptr;  // set to stop early; the result is marked interrupted
  // Called from the calling thread every progress_interval with how far the run has got, and
  // once more at the end; the run returns as soon as its work is done.
  std::function<void(const SweepProgress&)> progress;
  std::chrono::milliseconds progress_interval = kProgressInterval;
  // Optional: makes one observer per worker thread (none when empty). In an uncertain study it
  // sees each feasible design's statistics across the scenarios (AxisStatistics::values): on the
  // study's Pareto axes and its objective, NaN on every other metric.
  std::function<std::unique_ptr<FeasibleObserver>()> make_observer;
  // Places (rank key, grid index) whose standing is counted: SweepResult::ahead_of_places gives,
  // for each, the feasible designs that rank before it.
  std::vector<RankedIndex> count_ahead_of;
};

struct SweepResult {
  Counts counts;
  std::vector<Candidate> candidates;  // best first
  bool interrupted = false;
  std::unique_ptr<FeasibleObserver> observer;  // the merged observer, if one was asked for
  // The study's baseline, if it names one: in a grid run its rank among the feasible designs
  // evaluated, counted over all of them (not only those kept).
  std::optional<BaselineStanding> baseline;
  std::vector<std::uint64_t> ahead_of_places;  // one per SweepOptions::count_ahead_of
  // In a grid run, the feasible designs whose objective ties the best's (its objective key),
  // itself among them, counted over every design evaluated.
  std::optional<std::uint64_t> tied_with_best;
  // An uncertain study stopped while its ranked designs' spreads were computed: how many it kept
  // (the ranked list is cut there; the spreads have a fixed time once a stop is asked for).
  std::optional<std::size_t> spreads_cut_at;
  // The ranked designs' sensitivity, when the study lists sensitivity ranges.
  std::optional<SensitivityTable> sensitivity;
};

// The study's grid, whatever its "search" says. Throws InputError first unless the study is
// ready for a grid run (check_grid_ready with options.max_designs).
[[nodiscard]] SweepResult run_sweep(const Study& study, const SweepOptions& options);
// The same with the run's judges built once by the caller (the run command, which hands the
// same evaluation to its readiness check); the nominal ranks' count reuses its Evaluator.
[[nodiscard]] SweepResult run_sweep(const StudyEvaluation& evaluation, const SweepOptions& options);

}  // namespace drivesweep
