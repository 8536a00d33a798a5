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
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/rank_targets.hpp"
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

  // A design that met the geometric constraints (its belts as the geometric check fitted them),
  // judged by this worker's judge in batches of kBatchLanes in the order given: call finish()
  // when the worker is done. A feasible one is ranked; the observer, if any, sees what the
  // judge shows of it.
  void judge_design(const Design& d, const BeltFits& belts, std::uint64_t grid_index) {
    batch_[pending_] = d;
    batch_belts_[pending_] = belts;
    batch_index_[pending_++] = grid_index;
    if (pending_ == kBatchLanes) judge_batch();
  }
  // Judges the designs still waiting for a batch.
  void finish() {
    if (pending_ > 0) judge_batch();
  }

  Counts counts;
  TopK<> best;
  std::unique_ptr<FeasibleObserver> observer;
  // The designs whose standing is counted: a feasible baseline, the designs given a nominal
  // rank; each worker counts those ahead of them among its own designs.
  RankTargets targets;
  BestTie best_tie;  // the feasible designs at the best objective key
  // This worker's own judge, and whether it judges by the nominal metrics (read once here: the
  // pruned plan asks per run, where a virtual call would cost more than its answer).
  void set_judge(std::unique_ptr<DesignJudge> j) noexcept {
    judge = std::move(j);
    judges_nominal_metrics = judge->judges_nominal_metrics();
  }
  std::unique_ptr<DesignJudge> judge;
  bool judges_nominal_metrics = false;
  // Whether the stop flag cut this worker's work short: designs it took on and did not count.
  bool interrupted = false;
  // Where the (design, scenario) pairs judged are counted (none at the nominal values).
  std::atomic<std::uint64_t>* pairs = nullptr;

 private:
  void judge_batch() {
    const std::size_t n = pending_;
    pending_ = 0;
    judge->judge_batch(std::span(batch_).first(n), std::span(batch_belts_).first(n),
                       std::span(judgements_).first(n));
    if (judge->interrupted()) {
      interrupted = true;
      return;
    }
    // (Not at the nominal values: the counter is shared by the workers.)
    const std::uint64_t judged_pairs = n * judge->scenario_count();
    if (pairs && judged_pairs > 0) pairs->fetch_add(judged_pairs, std::memory_order_relaxed);
    for (std::size_t l = 0; l < n; ++l) {
      const Judgement& j = judgements_[l];
      if (j.rejection.verdict != Verdict::feasible) {
        reject(j.rejection);
      } else if (observer) {
        accept(j.key, batch_index_[l], batch_[l], *j.shown);
      } else {
        accept(j.key, batch_index_[l]);
      }
    }
  }

  // The designs waiting to be judged as a batch, with their belts and grid indices.
  std::array<Design, kBatchLanes> batch_{};
  std::array<BeltFits, kBatchLanes> batch_belts_{};
  std::array<std::uint64_t, kBatchLanes> batch_index_{};
  std::array<Judgement, kBatchLanes> judgements_{};
  std::size_t pending_ = 0;
};

}  // namespace drivesweep
