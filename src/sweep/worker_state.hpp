#pragma once
// What one worker thread of the sweep accumulates: counts, its own top-K and observer.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>

#include "drivesweep/sweep/best_tie.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/rank_targets.hpp"
#include "drivesweep/sweep/robust_judge.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {

// Cache-line aligned: the workers' states sit side by side in one vector, and their counts
// change on every design (unaligned, two cores would fight over the line they share).
struct alignas(64) WorkerState {
  WorkerState(std::size_t top, Counts zero) : counts(std::move(zero)), best(top) {}

  // n designs rejected by a constraint checked before the metrics.
  void reject(Verdict v, std::uint64_t n = 1) noexcept {
    counts.by_verdict[static_cast<std::size_t>(v)] += n;
  }
  // n designs rejected by a limit or for not reaching the objective.
  void reject(const Rejection& r, std::uint64_t n = 1) noexcept { counts.reject(r, n); }
  void accept(const RankKey& key, std::uint64_t grid_index, const Design& d, const Metrics& m) {
    accept(key, grid_index);
    if (observer) observer->observe(grid_index, d, m);
  }
  // A feasible design when there is no observer to see its metrics.
  void accept(const RankKey& key, std::uint64_t grid_index) {
    ++counts.feasible;
    best_tie.add(key.objective);
    count_if_ahead(key, grid_index);
    best.offer(key, grid_index);
  }
  // Counts a feasible design ahead of the targets it ranks before (when there are any).
  void count_if_ahead(const RankKey& key, std::uint64_t grid_index) noexcept {
    if (!targets.empty()) targets.count(key, grid_index);
  }

  // A design that met the geometric constraints, judged across an uncertain study's scenarios
  // (robust is set) and ranked by its statistic; the observer, if any, sees its statistics on
  // the Pareto axes (axes is set with it). Without an observer the designs are judged in groups
  // of kBatchLanes (RobustJudge::judge_group): call finish() when the worker is done.
  void judge_across_scenarios(const Design& d, std::uint64_t grid_index) {
    if (observer) {
      const RobustOutcome outcome = robust->judge(d);
      if (robust->interrupted()) {
        interrupted = true;
        return;
      }
      count_pairs(1);
      record_across_scenarios(d, grid_index, outcome);
      return;
    }
    robust_group[robust_pending] = d;
    robust_group_index[robust_pending++] = grid_index;
    if (robust_pending == kBatchLanes) judge_robust_group();
  }
  // Judges the designs still waiting for a group.
  void finish() {
    if (robust_pending > 0) judge_robust_group();
  }

  Counts counts;
  TopK<> best;
  std::unique_ptr<FeasibleObserver> observer;
  // The designs whose standing is counted: a feasible baseline, the designs given a nominal
  // rank; each worker counts those ahead of them among its own designs.
  RankTargets targets;
  BestTie best_tie;                     // the feasible designs at the best objective key
  std::unique_ptr<RobustJudge> robust;  // set in an uncertain study: this worker's own
  // Set with the observer in an uncertain study: what robust streams each design's metrics to.
  std::unique_ptr<AxisStatistics> axes;
  // Whether the stop flag cut this worker's work short: designs it took on and did not count.
  bool interrupted = false;
  // In an uncertain study: where the (design, scenario) pairs judged are counted.
  std::atomic<std::uint64_t>* pairs = nullptr;

 private:
  void judge_robust_group() {
    const std::size_t n = robust_pending;
    robust->judge_group(std::span(robust_group).first(n), std::span(robust_outcomes).first(n));
    robust_pending = 0;
    if (robust->interrupted()) {
      interrupted = true;
      return;
    }
    count_pairs(n);
    for (std::size_t l = 0; l < n; ++l) {
      record_across_scenarios(robust_group[l], robust_group_index[l], robust_outcomes[l]);
    }
  }
  void count_pairs(std::uint64_t designs) noexcept {
    if (pairs) pairs->fetch_add(designs * robust->scenario_count(), std::memory_order_relaxed);
  }
  // Counts design d by its outcome across the scenarios, ranks it when feasible, and lets the
  // observer, if any, see its statistics on the Pareto axes (those of the design last judged).
  void record_across_scenarios(const Design& d, std::uint64_t grid_index,
                               const RobustOutcome& outcome) {
    if (outcome.rejection.verdict != Verdict::feasible) {
      reject(outcome.rejection);
    } else if (observer) {
      accept(robust->rank_key(d, outcome), grid_index, d, axes->values(outcome.statistic));
    } else {
      accept(robust->rank_key(d, outcome), grid_index);
    }
  }

  // The designs waiting to be judged across the scenarios as a group, with their grid indices.
  std::array<Design, kBatchLanes> robust_group{};
  std::array<std::uint64_t, kBatchLanes> robust_group_index{};
  std::array<RobustOutcome, kBatchLanes> robust_outcomes{};
  std::size_t robust_pending = 0;
};

}  // namespace drivesweep
