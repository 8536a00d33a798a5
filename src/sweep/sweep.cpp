#include "drivesweep/sweep/sweep.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <thread>

#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/grid_cursor.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/stop_request.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"
#include "drivesweep/sweep/top_k.hpp"
#include "sweep/pruned_plan.hpp"
#include "sweep/worker_state.hpp"

namespace drivesweep {
namespace {

// Work is handed out in chunks from a shared counter: small enough to balance two cores, large
// enough that the counter is never contended. Plain: grid indices; pruned: groups.
constexpr std::uint64_t kPlainChunk = 1u << 14;
constexpr std::uint64_t kGroupChunk = 64;
// Within a chunk, the stop flag is polled every so many designs (a slow model's chunk of grid
// indices takes seconds).
constexpr std::uint64_t kStopPollDesigns = 64;

struct SharedProgress {
  explicit SharedProgress(std::uint64_t items_in_run) : item_count(items_in_run) {}
  std::uint64_t item_count;             // the work items of the run
  std::atomic<std::uint64_t> next{0};   // the next unclaimed work item
  std::atomic<std::uint64_t> done{0};   // raw designs accounted for
  std::atomic<std::uint64_t> items{0};  // work items finished
  std::atomic<std::uint64_t> pairs{0};  // (design, scenario) pairs computed

  [[nodiscard]] SweepProgress now() const noexcept {
    SweepProgress p{done.load(), pairs.load(), 0};
    const std::uint64_t finished = items.load();
    if (finished > 0 && p.pairs > 0) {
      const double share = static_cast<double>(finished) / static_cast<double>(item_count);
      p.pairs_estimated =
          std::max(p.pairs, static_cast<std::uint64_t>(static_cast<double>(p.pairs) / share));
    }
    return p;
  }
};

// Claims chunks of [0, item_count) until none is left or the run is stopped; calls
// work(begin, end) for each, which returns the raw designs it accounted for.
template <class Work>
void claim_chunks(std::uint64_t item_count, std::uint64_t chunk, SharedProgress& progress,
                  const std::atomic<bool>* stop, Work&& work) {
  while (!stop_requested(stop)) {
    const std::uint64_t begin = progress.next.fetch_add(chunk, std::memory_order_relaxed);
    if (begin >= item_count) break;
    const std::uint64_t end = std::min(item_count, begin + chunk);
    progress.done.fetch_add(work(begin, end), std::memory_order_relaxed);
    progress.items.fetch_add(end - begin, std::memory_order_relaxed);
  }
}

// Every raw design in turn: the reference the pruned plan is tested against (--no-prune). Those
// that meet the geometric constraints go to the worker's judge kBatchLanes at a time, in grid
// order: a batch may span chunks, and a worker claims its chunks in increasing order.
void plain_worker(const Grid& grid, const Evaluator& evaluator, SharedProgress& progress,
                  const std::atomic<bool>* stop, WorkerState& state) {
  claim_chunks(grid.size(), kPlainChunk, progress, stop,
               [&](std::uint64_t begin, std::uint64_t end) {
                 GridCursor cursor(grid, begin);
                 BeltFits belts;  // as the geometric check fits them
                 for (std::uint64_t i = begin; i < end; ++i) {
                   if (i % kStopPollDesigns == 0 && stop_requested(stop)) {
                     state.interrupted = true;
                     break;
                   }
                   const Verdict v = evaluator.geometric_verdict(cursor.design(), belts);
                   if (v != Verdict::feasible) {
                     state.reject(v);
                   } else {
                     state.judge_design(cursor.design(), belts, i);
                   }
                   if (i + 1 < end) cursor.advance();
                 }
                 return end - begin;
               });
}

void pruned_worker(const PrunedPlan& plan, SharedProgress& progress, const std::atomic<bool>* stop,
                   WorkerState& state) {
  const auto queue = std::make_unique<PrunedPlan::GroupQueue>();
  claim_chunks(plan.group_count(), kGroupChunk, progress, stop,
               [&](std::uint64_t begin, std::uint64_t end) {
                 plan.evaluate_groups(begin, end, *queue, state);
                 return (end - begin) * plan.designs_per_group();
               });
}

// The calling thread's wait for the workers while it reports progress: woken by the last worker
// to finish, so that a run ends as soon as its work does (no tick is waited out).
class Finish {
 public:
  explicit Finish(unsigned workers) : left_(workers) {}
  void one_done() {
    const std::lock_guard lock(mutex_);
    if (--left_ == 0) done_.notify_all();
  }
  // Waits until every worker is done or `interval` has passed; true when every one is done.
  bool wait_for(std::chrono::milliseconds interval) {
    std::unique_lock lock(mutex_);
    return done_.wait_for(lock, interval, [&] { return left_ == 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  unsigned left_;
};

// Runs `worker(state)` on `jobs` threads. The calling thread reports progress, when there is any
// to report, every kProgressInterval until the workers are done; otherwise it is one of them.
// Each worker counts the feasible designs ahead of each of `targets`.
// Each worker judges designs with its own judge (StudyEvaluation::make_judge), which shows its
// observer (if any) what the observer sees of each feasible design.
template <class Worker>
std::vector<WorkerState> run_workers(const SweepOptions& options, const Study& study,
                                     const RankTargets& targets, const StudyEvaluation& evaluation,
                                     SharedProgress& progress, Worker&& worker) {
  const unsigned jobs = std::max(1u, options.jobs);
  std::vector<WorkerState> states;
  for (unsigned j = 0; j < jobs; ++j) {
    states.emplace_back(options.top, counts_for(study));
    WorkerState& s = states.back();
    s.set_judge(evaluation.make_judge());
    s.judge->stop_on(options.stop);
    s.pairs = &progress.pairs;
    if (options.make_observer) {
      s.observer = options.make_observer();
      s.judge->show_pareto_statistics();
    }
    states.back().targets = targets;
  }
  const bool caller_works = !options.progress;
  Finish finish(caller_works ? jobs - 1 : jobs);
  std::vector<std::jthread> threads;
  const auto work = [&](WorkerState& state) {
    worker(state);
    state.finish();  // the designs still waiting for a group
  };
  for (unsigned j = caller_works ? 1 : 0; j < jobs; ++j) {
    threads.emplace_back([&, j] {
      work(states[j]);
      finish.one_done();
    });
  }
  if (caller_works) work(states[0]);
  if (options.progress) {
    do {
      options.progress(progress.now());
    } while (!finish.wait_for(options.progress_interval));
  }
  threads.clear();  // joins
  if (options.progress) options.progress(progress.now());
  return states;
}

// Merges the workers' counts, rankings, observers, ties with the best and counts of designs
// ahead of the targets (the first `places` asked for, then a feasible baseline's); ties break by
// grid index, so the merge order does not matter.
SweepResult merge(std::vector<WorkerState>& states, const Study& study, const Grid& grid,
                  const Evaluator& evaluator, std::size_t top, RankTargets targets,
                  const std::optional<BaselineStanding>& baseline, std::size_t places) {
  SweepResult result;
  result.counts = counts_for(study);
  TopK<> best(top);
  BestTie best_tie;
  for (WorkerState& s : states) {
    result.interrupted = result.interrupted || s.interrupted;
    best.merge(s.best);
    best_tie.merge(s.best_tie);
    result.counts.add(s.counts);
    targets.merge(s.targets);
    if (!s.observer) continue;
    if (result.observer) {
      result.observer->merge(*s.observer);
    } else {
      result.observer = std::move(s.observer);
    }
  }
  result.counts.total = grid.size();
  result.baseline = baseline;
  for (std::size_t i = 0; i < places; ++i) result.ahead_of_places.push_back(targets.ahead(i));
  // A feasible baseline's place is the last target (run_sweep).
  if (baseline && baseline->feasible() && !targets.empty()) {
    result.baseline->ahead = targets.ahead(places);
  }
  result.tied_with_best = best_tie.count();
  for (const RankedIndex& r : best.sorted()) {
    Candidate c;
    c.rank = result.candidates.size() + 1;
    c.grid_index = r.index;
    c.key = r.key;
    grid.design_at(r.index, c.design);
    result.candidates.push_back(c);
  }
  // The ranked designs' metrics (every one met the constraints).
  std::vector<Design> designs;
  for (const Candidate& c : result.candidates) designs.push_back(c.design);
  const std::vector<Metrics> metrics = evaluator.metrics_of(designs);
  for (std::size_t i = 0; i < metrics.size(); ++i) result.candidates[i].metrics = metrics[i];
  // The designs the observer shows at the nominal values (an uncertain study's Pareto groups).
  if (result.observer) {
    result.observer->show_at_nominal(
        evaluator.metrics_of(result.observer->designs_shown_at_nominal()));
  }
  return result;
}

// How long the ranked designs' spreads across the scenarios may take once the run is stopped:
// each is one design's every scenario (25 ms or more at a million), so that a stop is answered
// within half a second however many designs are kept.
constexpr std::chrono::milliseconds kSpreadTimeAfterStop{300};

// Gives the ranked designs their spread across the scenarios, best first, and in a study with
// Pareto metrics their statistics on its axes. A stopped run keeps
// those whose spread was finished within kSpreadTimeAfterStop (at least the best) and drops the
// rest of its ranked list, noted in spreads_cut_at: its results cover what it finished.
void add_spreads(const StudyEvaluation& evaluation, const std::atomic<bool>* stop,
                 SweepResult& result) {
  const std::unique_ptr<DesignJudge> judge = evaluation.make_judge();
  if (!evaluation.study().report.pareto.empty()) judge->show_pareto_statistics();
  const auto deadline = std::chrono::steady_clock::now() + kSpreadTimeAfterStop;
  for (std::size_t i = 0; i < result.candidates.size(); ++i) {
    if (i > 0 && stop_requested(stop) && std::chrono::steady_clock::now() > deadline) {
      result.spreads_cut_at = i;
      result.candidates.resize(i);
      result.interrupted = true;
      return;
    }
    judge->add_spread(result.candidates[i]);
  }
}

// Gives an uncertain study's ranked designs their rank in a sweep of the nominal study that
// counts the feasible designs ahead of each (the same enumeration, threads and stop flag; no
// progress or observer; none kept). An interrupted count gives none.
// The count reuses the run's Evaluator (StudyEvaluation::nominal_view).
void add_nominal_ranks(const StudyEvaluation& evaluation, const SweepOptions& options,
                       SweepResult& result) {
  const StudyEvaluation nominal = StudyEvaluation::nominal_view(evaluation);
  const NominalTargets targets = nominal_targets(nominal.nominal(), result.candidates);
  SweepOptions nominal_options;
  nominal_options.jobs = options.jobs;
  nominal_options.top = 0;
  nominal_options.prune = options.prune;
  nominal_options.max_designs = options.max_designs;
  nominal_options.stop = options.stop;
  nominal_options.count_ahead_of = targets.places;
  const SweepResult counted = run_sweep(nominal, nominal_options);
  result.interrupted = result.interrupted || counted.interrupted;
  if (!counted.interrupted) set_nominal_ranks(targets, counted.ahead_of_places, result.candidates);
}

}  // namespace

NominalTargets nominal_targets(const Evaluator& evaluator, const std::vector<Candidate>& ranked) {
  NominalTargets targets;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const Evaluation e = evaluator.evaluate(ranked[i].design);
    if (e.verdict != Verdict::feasible) continue;
    targets.places.push_back({evaluator.rank_key(e.metrics), ranked[i].grid_index});
    targets.ranked.push_back(i);
  }
  return targets;
}

void set_nominal_ranks(const NominalTargets& targets, const std::vector<std::uint64_t>& ahead,
                       std::vector<Candidate>& ranked) {
  for (std::size_t i = 0; i < targets.ranked.size() && i < ahead.size(); ++i) {
    ranked[targets.ranked[i]].nominal_rank = static_cast<std::size_t>(ahead[i] + 1);
  }
}

Study nominal_study(const Study& study) {
  Study nominal = study;
  nominal.uncertainty.reset();
  nominal.objective->statistic.reset();
  for (MetricLimit& limit : nominal.constraints.limits) limit.probability.reset();
  nominal.baseline.reset();
  return nominal;
}

SweepResult run_sweep(const Study& study, const SweepOptions& options) {
  const StudyEvaluation evaluation(study);  // the run's judges
  return run_sweep(evaluation, options);
}

SweepResult run_sweep(const StudyEvaluation& evaluation, const SweepOptions& options) {
  const Study& study = evaluation.study();
  check_grid_ready(study, options.max_designs);
  const Grid grid(study);
  const Evaluator& evaluator = evaluation.nominal();
  const std::optional<PrunedPlan> plan =
      options.prune ? PrunedPlan::make(study, grid, evaluator) : std::nullopt;
  SharedProgress progress(plan ? plan->group_count() : grid.size());
  std::optional<BaselineStanding> baseline;
  std::optional<RankedIndex> baseline_entry;  // a feasible baseline's place in the ranking
  if (evaluation.has_baseline()) {
    BaselineJudgement judged = evaluation.baseline(grid.index_of(study.baseline->design));
    baseline = judged.standing;
    baseline_entry = judged.place;
  }
  // The places counted: those asked for, then a feasible baseline's.
  std::vector<RankedIndex> places = options.count_ahead_of;
  if (baseline_entry) places.push_back(*baseline_entry);
  const RankTargets targets(places);
  const std::size_t asked = options.count_ahead_of.size();
  SweepResult result;
  if (!plan) {
    auto states = run_workers(options, study, targets, evaluation, progress, [&](WorkerState& s) {
      plain_worker(grid, evaluator, progress, options.stop, s);
    });
    result = merge(states, study, grid, evaluator, options.top, targets, baseline, asked);
    result.interrupted = result.interrupted || progress.items.load() < grid.size();
  } else {
    progress.done = plan->ride_height_rejections();
    auto states = run_workers(options, study, targets, evaluation, progress, [&](WorkerState& s) {
      pruned_worker(*plan, progress, options.stop, s);
    });
    result = merge(states, study, grid, evaluator, options.top, targets, baseline, asked);
    result.counts.by_verdict[static_cast<std::size_t>(Verdict::ride_height)] +=
        plan->ride_height_rejections();
    result.interrupted = result.interrupted || progress.items.load() < plan->group_count();
  }
  if (evaluation.across_scenarios()) {
    add_spreads(evaluation, options.stop, result);
    add_nominal_ranks(evaluation, options, result);
  }
  if (!study.report.sensitivity.empty() && study.objective) {
    result.sensitivity = compute_sensitivity(study, result.candidates);
  }
  return result;
}

}  // namespace drivesweep
