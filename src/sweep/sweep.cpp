#include "drivesweep/sweep/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {
namespace {

// Grid indices are handed out in chunks: small enough to balance two cores, large enough that
// the shared counter is never contended.
constexpr std::uint64_t kChunk = 1u << 14;

struct WorkerState {
  explicit WorkerState(std::size_t top) : best(top) {}
  Counts counts;
  TopK best;
  std::unique_ptr<FeasibleObserver> observer;
};

void evaluate_chunks(const Grid& grid, const Evaluator& evaluator, std::atomic<std::uint64_t>& next,
                     std::atomic<std::uint64_t>& done, const std::atomic<bool>* stop,
                     WorkerState& state) {
  Design design;
  const std::uint64_t size = grid.size();
  while (!(stop && stop->load(std::memory_order_relaxed))) {
    const std::uint64_t begin = next.fetch_add(kChunk, std::memory_order_relaxed);
    if (begin >= size) break;
    const std::uint64_t end = std::min(size, begin + kChunk);
    for (std::uint64_t i = begin; i < end; ++i) {
      grid.design_at(i, design);
      const Evaluation e = evaluator.evaluate(design);
      if (e.verdict == Verdict::feasible) {
        ++state.counts.feasible;
        state.best.offer(evaluator.rank_key(e.objective), i);
        if (state.observer) state.observer->observe(i, design, e.metrics);
      } else {
        ++state.counts.by_verdict[static_cast<std::size_t>(e.verdict)];
      }
    }
    done.fetch_add(end - begin, std::memory_order_relaxed);
  }
}

}  // namespace

std::uint64_t Counts::evaluated() const noexcept {
  std::uint64_t n = feasible;
  for (std::size_t v = 1; v < kVerdictCount; ++v) n += by_verdict[v];
  return n;
}

SweepResult run_sweep(const Study& study, const SweepOptions& options) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  const unsigned jobs = std::max(1u, options.jobs);
  std::vector<WorkerState> states;
  for (unsigned j = 0; j < jobs; ++j) {
    states.emplace_back(options.top);
    if (options.make_observer) states.back().observer = options.make_observer();
  }
  std::atomic<std::uint64_t> next{0};
  std::atomic<std::uint64_t> done{0};
  {
    std::vector<std::jthread> workers;
    for (unsigned j = 0; j < jobs; ++j) {
      workers.emplace_back(
          [&, j] { evaluate_chunks(grid, evaluator, next, done, options.stop, states[j]); });
    }
    if (options.progress) {
      while (done.load() < grid.size() && !(options.stop && options.stop->load())) {
        options.progress(done.load());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
  }
  SweepResult result;
  TopK best(options.top);
  for (const WorkerState& s : states) {
    best.merge(s.best);
    result.counts.feasible += s.counts.feasible;
    for (std::size_t v = 0; v < kVerdictCount; ++v) {
      result.counts.by_verdict[v] += s.counts.by_verdict[v];
    }
  }
  if (options.make_observer) {
    result.observer = std::move(states.front().observer);
    for (std::size_t j = 1; j < states.size(); ++j) result.observer->merge(*states[j].observer);
  }
  result.counts.total = grid.size();
  result.interrupted = result.counts.evaluated() < grid.size();
  if (options.progress) options.progress(done.load());
  for (const RankedIndex& r : best.sorted()) {
    Candidate c;
    c.rank = result.candidates.size() + 1;
    c.grid_index = r.index;
    grid.design_at(r.index, c.design);
    c.metrics = evaluator.evaluate(c.design).metrics;
    result.candidates.push_back(c);
  }
  return result;
}

}  // namespace drivesweep
