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
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid_readiness.hpp"
#include "drivesweep/sweep/robust_judge.hpp"

namespace drivesweep {

// Each design counted once, under the first constraint it fails (the counts' order,
// docs/study-format.md); a design rejected by the limits also under the first limit it fails.
struct Counts {
  std::uint64_t total = 0;  // the raw grid size
  std::uint64_t feasible = 0;
  std::array<std::uint64_t, kVerdictCount> by_verdict{};  // index Verdict; [feasible] unused
  // Per entry of study.constraints.limits; sums to rejected(Verdict::limits). counts_for sizes it.
  std::vector<std::uint64_t> by_limit;

  [[nodiscard]] std::uint64_t rejected(Verdict v) const noexcept {
    return by_verdict[static_cast<std::size_t>(v)];
  }
  // The designs counted under r: a limit's own count, else its verdict's.
  [[nodiscard]] std::uint64_t rejected(const Rejection& r) const noexcept {
    return r.verdict == Verdict::limits ? by_limit[r.limit] : rejected(r.verdict);
  }
  // n designs rejected by r (r.verdict is not feasible).
  void reject(const Rejection& r, std::uint64_t n = 1) noexcept {
    by_verdict[static_cast<std::size_t>(r.verdict)] += n;
    if (r.verdict == Verdict::limits) by_limit[r.limit] += n;
  }
  void add(const Counts& other) noexcept;  // other counts part of the same study's designs
  // The designs judged: feasible + every rejection; total once a run is complete.
  [[nodiscard]] std::uint64_t evaluated() const noexcept;
  // The constraint that removed the last designs standing: of those that rejected any design,
  // the last in the order they are applied (limits in their listed order). Nothing feasible,
  // this is the one that made the difference: every design that met the constraints before it
  // failed it. Verdict::feasible when nothing was rejected.
  [[nodiscard]] Rejection last_rejecting() const noexcept;
};

// Zero counts for `study`: by_limit holds one entry per limit.
[[nodiscard]] Counts counts_for(const Study& study);
// Why nothing is feasible, from the counts: "wheel_speed_match removed the last designs
// standing: it rejected the 12 that met every constraint applied before it".
[[nodiscard]] std::string no_feasible_reason(const Study& study, const Counts& c);

struct Candidate {
  std::size_t rank = 0;  // 1-based
  std::uint64_t grid_index = 0;
  Design design;
  Metrics metrics;  // at the nominal values
  // An uncertain study's: its objective across the scenarios (what it is ranked by), and its
  // rank at the nominal values among the designs feasible there, counted over all of them (none
  // when it is infeasible there, or the count was interrupted).
  std::optional<RobustSpread> robust;
  std::optional<std::size_t> nominal_rank;
  // Where it ranks (the objective's key, then the secondary objective's): what tells whether it
  // ties another ranked design. Unset (zero) for a design NLopt's relaxation found alone.
  RankKey key;
};

// What a candidate is ranked by: its objective's value, or an uncertain study's statistic.
[[nodiscard]] double ranked_value(const Study& study, const Candidate& c) noexcept;

// The study at its nominal values alone: no scenarios, statistic or probabilities, no baseline.
[[nodiscard]] Study nominal_study(const Study& study);

// Where an uncertain study's ranked designs stand at the nominal values: the place (rank key at
// the nominal values, grid index) of each that is feasible there, and which of the ranked
// designs it is. `nominal` is nominal_study(study).
struct NominalTargets {
  std::vector<RankedIndex> places;
  std::vector<std::size_t> ranked;  // places[i] is that of ranked[ranked[i]]
};
[[nodiscard]] NominalTargets nominal_targets(const Study& nominal,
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
};

// An uncertain study's baseline, which judge_baseline judged at the nominal values: if it meets
// the geometric constraints, judged across the scenarios, its verdict that one and, when it
// passes, its objective the statistic (its metrics stay the nominal ones); the outcome then.
std::optional<RobustOutcome> judge_baseline_across_scenarios(BaselineStanding& standing,
                                                             const Study& study,
                                                             const Evaluator& evaluator,
                                                             const ScenarioSet& scenarios);

// The study's grid, whatever its "search" says. Throws InputError first unless the study is
// ready for a grid run (check_grid_ready with options.max_designs).
[[nodiscard]] SweepResult run_sweep(const Study& study, const SweepOptions& options);

}  // namespace drivesweep
