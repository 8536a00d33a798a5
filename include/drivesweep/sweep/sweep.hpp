#pragma once
// The batch engine: evaluates every design of a study's grid on N threads, counts what each
// constraint rejects and keeps the best designs. The result does not depend on N.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid_readiness.hpp"

namespace drivesweep {

struct Counts {
  std::uint64_t total = 0;  // the raw grid size
  std::uint64_t feasible = 0;
  std::array<std::uint64_t, kVerdictCount> by_verdict{};  // index Verdict; [feasible] unused
  [[nodiscard]] std::uint64_t rejected(Verdict v) const noexcept {
    return by_verdict[static_cast<std::size_t>(v)];
  }
  [[nodiscard]] std::uint64_t evaluated() const noexcept;  // feasible + every rejection
  // The constraint that rejected the most designs (the first in verdict order on a tie).
  [[nodiscard]] Verdict most_rejecting() const noexcept;
};

struct Candidate {
  std::size_t rank = 0;  // 1-based
  std::uint64_t grid_index = 0;
  Design design;
  Metrics metrics;
};

// Sees every feasible design of a run (for example a Pareto archive). Each worker thread gets
// its own from SweepOptions::make_observer; after the run they are merged into the first, so
// merge() must give the same state whatever the split of the grid.
class FeasibleObserver {
 public:
  virtual ~FeasibleObserver() = default;
  virtual void observe(std::uint64_t grid_index, const Design& d, const Metrics& m) = 0;
  virtual void merge(FeasibleObserver& other) = 0;
};

struct SweepOptions {
  unsigned jobs = 1;
  std::size_t top = 20;
  // Enumerate only what can pass the ride height and wheel-speed match, counting the rest
  // arithmetically (same counts and ranking); false runs every raw design (--no-prune).
  bool prune = true;
  double max_designs = kDefaultMaxDesigns;  // the largest raw grid accepted (--max-designs)
  const std::atomic<bool>* stop = nullptr;  // set to stop early; the result is marked interrupted
  // Called from the calling thread about ten times a second with the designs done so far.
  std::function<void(std::uint64_t done)> progress;
  // Optional: makes one observer per worker thread (none when empty).
  std::function<std::unique_ptr<FeasibleObserver>()> make_observer;
};

struct SweepResult {
  Counts counts;
  std::vector<Candidate> candidates;  // best first
  bool interrupted = false;
  std::unique_ptr<FeasibleObserver> observer;  // the merged observer, if one was asked for
};

// The study's grid, whatever its "search" says. Throws InputError first unless the study is
// ready for a grid run (check_grid_ready with options.max_designs).
[[nodiscard]] SweepResult run_sweep(const Study& study, const SweepOptions& options);

}  // namespace drivesweep
