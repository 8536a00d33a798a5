#include "drivesweep/search/search.hpp"

#include <algorithm>
#include <memory>
#include <random>

#include "drivesweep/search/buildable_search.hpp"
#include "drivesweep/search/continuous_problem.hpp"
#include "drivesweep/search/multi_start.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/study/study_description.hpp"
#include "drivesweep/sweep/design_judge.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/scenario_set.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"

namespace drivesweep {
namespace {

NloptSettings nlopt_settings(const SearchOptions& o, const std::atomic<bool>* stop,
                             EvaluationBudget& budget) {
  NloptSettings s;
  s.budget = &budget;
  s.algorithm = o.algorithm;
  s.local_algorithm = o.local_algorithm;
  s.max_evaluations = o.max_evaluations;
  s.relative_tolerance = o.relative_tolerance;
  s.seed = static_cast<unsigned long>(o.seed);
  s.stop = stop;
  return s;
}

SearchStrategy strategy_of(const SearchSpace& space) {
  if (!space.has_continuous()) return SearchStrategy::discrete;
  return space.has_discrete() ? SearchStrategy::mixed : SearchStrategy::continuous;
}

// Uniform points in the box. std::mt19937_64 is specified exactly by the standard and the
// conversion to [0, 1) is done here, so every platform draws the same points for a seed.
void add_seeded_starts(const ContinuousProblem& p, std::uint64_t seed, std::size_t n,
                       std::vector<StartPoint>& starts) {
  std::mt19937_64 rng(seed);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> x;
    for (const ProblemVariable& v : p.variables()) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      x.push_back(v.lo + u * (v.hi - v.lo));
    }
    starts.push_back({"seeded " + std::to_string(k + 1), std::move(x)});
  }
}

// The relaxation's starts: the best distinct buildable designs found (the "best grid points"),
// else the centre of the box; then seeded points up to `starts`.
std::vector<StartPoint> relaxation_starts(const ContinuousProblem& p, const SearchOptions& o,
                                          const std::vector<Candidate>& best) {
  const auto n = static_cast<std::size_t>(o.starts);
  std::vector<StartPoint> starts;
  for (const Candidate& c : best) {
    if (starts.size() == n) break;
    std::vector<double> x = p.coordinates_of(c.design);
    const bool seen =
        std::any_of(starts.begin(), starts.end(), [&](const StartPoint& s) { return s.x == x; });
    if (!seen) starts.push_back({"best buildable design " + std::to_string(c.rank), x});
  }
  if (starts.empty()) starts.push_back({"centre", p.centre()});
  add_seeded_starts(p, o.seed, n - std::min(n, starts.size()), starts);
  return starts;
}

void describe_relaxation(const ContinuousProblem& p, const SearchSpace& space, OptimizerReport& o) {
  for (const ProblemVariable& v : p.variables()) {
    const SpaceAxis& a = space.axes()[v.axis];
    o.variables.push_back({a.parameter, a.continuous, v.lo, v.hi, a.values.size()});
  }
  o.eliminations = p.eliminations();
  for (const ProblemConstraint& c : p.constraints()) o.constraints.push_back(c.description);
}

// With every axis continuous the relaxation is the problem, and its optimum is buildable.
BuildableResult continuous_only(const Study& study, const ContinuousProblem& p, bool interrupted) {
  BuildableResult b;
  b.counts = counts_for(study);
  b.counts.total = 1;
  b.interrupted = interrupted;
  b.designs_judged = 1;
  if (const auto& best = p.points().best()) {
    b.counts.feasible = 1;
    b.candidates.push_back(
        {1, 0, best->design, best->metrics, std::nullopt, std::nullopt, {}, std::nullopt});
  } else if (!interrupted) {
    const auto binding = p.binding();
    b.counts.reject(binding ? binding->rejection() : Rejection{Verdict::limits, 0});
  }
  return b;
}

// The grid's verdict on a design the search found (not NLopt's): the run's judge's (across an
// uncertain study's scenarios, its objective then the statistic), with the design's nominal
// metrics. `evaluations` counts one model evaluation per design checked (its nominal metrics)
// and one per scenario it is judged or spread in.
class FinalCheck {
 public:
  FinalCheck(const StudyEvaluation& evaluation, std::uint64_t& evaluations)
      : evaluator_(evaluation.nominal()),
        evaluations_(evaluations),
        judge_(evaluation.make_judge()) {}

  // The design with its nominal metrics and objective, when it is feasible.
  [[nodiscard]] std::optional<SearchPoint> feasible_point(const Design& d) {
    ++evaluations_;
    BeltFits belts;
    if (evaluator_.geometric_verdict(d, belts) != Verdict::feasible) return std::nullopt;
    const Judgement j = judge_->judge(d, belts);
    evaluations_ += judge_->scenario_count();
    if (j.rejection.verdict != Verdict::feasible) return std::nullopt;
    // The nominal metrics: the judge's, when it judged at the nominal values.
    if (j.nominal_metrics != nullptr) return SearchPoint{d, *j.nominal_metrics, j.objective};
    return SearchPoint{d, evaluator_.evaluate(d).metrics, j.objective};
  }

  // Each candidate's spread across the scenarios (none at the nominal values).
  void add_spreads(std::vector<Candidate>& candidates) {
    for (Candidate& c : candidates) {
      judge_->add_spread(c);
      evaluations_ += judge_->scenario_count();
    }
  }

 private:
  const Evaluator& evaluator_;
  std::uint64_t& evaluations_;
  std::unique_ptr<DesignJudge> judge_;
};

// Re-checks NLopt's candidates and ranks the survivors.
std::vector<Candidate> recheck(FinalCheck& check, std::vector<Candidate> candidates) {
  std::vector<Candidate> out;
  for (Candidate& c : candidates) {
    const std::optional<SearchPoint> p = check.feasible_point(c.design);
    if (!p) continue;
    c.metrics = p->metrics;
    c.rank = out.size() + 1;
    out.push_back(std::move(c));
  }
  return out;
}

// A discrete-only uncertain study's ranked designs get their rank in the buildable search of
// the nominal study, which counts the feasible designs ahead of each (as a grid run does); its
// model evaluations are the buildable search's too. An interrupted count gives none.
// The count reuses the run's Evaluator and search space: the nominal study's axes are the
// study's (StudyEvaluation::nominal_view).
void add_nominal_ranks(const StudyEvaluation& evaluation, const SearchSpace& space,
                       const SearchRunOptions& options, SearchResult& r) {
  const StudyEvaluation nominal = StudyEvaluation::nominal_view(evaluation);
  const NominalTargets targets = nominal_targets(nominal.nominal(), r.sweep.candidates);
  BuildableOptions o;
  o.top = 0;
  o.stop = options.stop;
  o.count_ahead_of = targets.places;
  const BuildableResult b = search_buildable(nominal, space, o);
  r.optimizer.buildable_evaluations += b.model_evaluations;
  r.sweep.interrupted = r.sweep.interrupted || b.interrupted;
  if (!b.interrupted) set_nominal_ranks(targets, b.ahead_of_places, r.sweep.candidates);
}

// Nothing buildable is feasible: the constraint that removed the last designs standing.
Binding buildable_binding(const Study& study, const BuildableResult& b) {
  const Rejection last = b.counts.last_rejecting();
  Binding binding;
  binding.verdict = last.verdict;
  binding.limit = last.limit;
  binding.description = std::string(to_string(last.verdict));
  if (last.verdict == Verdict::limits) {
    binding.description = limit_name(study.constraints.limits[last.limit]);
  }
  return binding;
}

}  // namespace

std::string_view to_string(SearchStrategy s) noexcept {
  switch (s) {
    case SearchStrategy::discrete:
      return "discrete";
    case SearchStrategy::mixed:
      return "mixed";
    case SearchStrategy::continuous:
      return "continuous";
  }
  return "discrete";
}

std::optional<Termination> OptimizerReport::termination() const noexcept {
  if (relaxation_runs.empty()) return std::nullopt;
  return relaxation_runs[std::min(best_run, relaxation_runs.size() - 1)].summary.termination;
}

std::optional<std::string> OptimizerReport::not_a_bound() const {
  if (relaxation_runs.empty()) return "the continuous relaxation was not run";
  for (std::size_t i = 0; i < relaxation_runs.size(); ++i) {
    const NloptSummary& s = relaxation_runs[i].summary;
    if (s.interrupted) return std::string("the search was interrupted");
    switch (s.termination) {
      case Termination::success:
      case Termination::stopval_reached:
      case Termination::ftol_reached:
      case Termination::xtol_reached:
      case Termination::roundoff_limited:
        continue;
      default:
        return "run " + std::to_string(i + 1) + " (" + relaxation_runs[i].start + ") ended " +
               std::string(to_string(s.termination));
    }
  }
  return std::nullopt;
}

SearchResult run_search(const Study& study, const SearchRunOptions& options) {
  const StudyEvaluation evaluation(study);  // the run's judges
  check_ready_to_run(evaluation, SearchMethod::nlopt, options.max_designs);
  return run_search(evaluation, options);
}

SearchResult run_search(const StudyEvaluation& evaluation, const SearchRunOptions& options) {
  const Study& study = evaluation.study();
  const SearchSpace space(study);
  ContinuousProblem relaxation(evaluation, space, ContinuousProblem::Mode::relaxation,
                               space.base());
  SearchResult result;
  OptimizerReport& o = result.optimizer;
  FinalCheck check(evaluation, o.recheck_evaluations);
  o.options = study.search_options;
  o.strategy = strategy_of(space);
  o.raw_grid_size = space.discrete_size();
  o.raw_grid = space.discrete_count();
  describe_relaxation(relaxation, space, o);

  EvaluationBudget budget(static_cast<std::uint64_t>(study.search_options.max_evaluations),
                          study.objective->maximize, options.progress);
  const NloptSettings settings = nlopt_settings(study.search_options, options.stop, budget);
  BuildableOptions buildable_options{
      options.top, options.stop, settings, std::nullopt, options.enumeration_progress, {}};
  BuildableResult b;
  auto interrupted = [&] {
    return std::any_of(o.relaxation_runs.begin(), o.relaxation_runs.end(),
                       [](const RunRecord& r) { return r.summary.interrupted; });
  };
  if (o.strategy == SearchStrategy::discrete) {
    b = search_buildable(evaluation, space, buildable_options);
    if (!b.interrupted) {
      o.relaxation_runs = solve_from_starts(relaxation, settings,
                                            relaxation_starts(relaxation, o.options, b.candidates));
    }
  } else {
    o.relaxation_runs =
        solve_from_starts(relaxation, settings, relaxation_starts(relaxation, o.options, {}));
    if (o.strategy == SearchStrategy::continuous || interrupted()) {
      b = continuous_only(study, relaxation, interrupted());
    } else {
      if (relaxation.points().best()) buildable_options.hint = relaxation.points().best()->design;
      b = search_buildable(evaluation, space, buildable_options);
    }
    b.candidates = recheck(check, std::move(b.candidates));
  }
  check.add_spreads(b.candidates);
  o.lookups = b.lookups;
  o.relaxation_evaluations = relaxation.model_evaluations();
  o.buildable_evaluations = b.model_evaluations;
  o.designs_judged = b.designs_judged;
  o.designs_checked = b.designs_checked;
  o.combination_runs = b.continuous_runs;
  o.combination_terminations = b.terminations;
  o.budget = budget.limit();
  o.budget_spent = budget.spent();
  o.buildable_cut_short = b.budget_spent;
  for (std::size_t i = 0; i < o.relaxation_runs.size(); ++i) {
    const auto& best = relaxation.points().best();
    if (best && o.relaxation_runs[i].best_objective == best->objective) {
      o.best_run = i;
      break;
    }
  }

  if (const auto& best = relaxation.points().best())
    o.relaxed_optimum = check.feasible_point(best->design);
  // A buildable design is a point of the relaxation: the bound is never worse than it (a local
  // optimiser may stop at a worse local optimum of the relaxation).
  if (!b.candidates.empty() && !o.relaxation_runs.empty()) {
    const Candidate& c = b.candidates.front();
    const double objective = ranked_value(study, c);
    const bool better = !o.relaxed_optimum ||
                        (study.objective->maximize ? objective > o.relaxed_optimum->objective
                                                   : objective < o.relaxed_optimum->objective);
    if (better) o.relaxed_optimum = SearchPoint{c.design, c.metrics, objective};
  }
  const bool stopped = b.interrupted || interrupted();
  if (b.counts.feasible == 0 && !stopped && !b.budget_spent) {
    if (!relaxation.points().best()) o.binding = relaxation.binding();
    if (!o.binding) o.binding = buildable_binding(study, b);
  }
  result.sweep.counts = b.counts;
  result.sweep.candidates = std::move(b.candidates);
  result.sweep.interrupted = stopped;
  if (study.uncertainty && o.strategy == SearchStrategy::discrete && !stopped) {
    add_nominal_ranks(evaluation, space, options, result);
  }
  // The baseline's verdict and metrics; no rank: the search evaluates only some designs.
  if (evaluation.has_baseline()) {
    result.sweep.baseline = evaluation.baseline(std::nullopt).standing;
  }
  if (!study.report.sensitivity.empty()) {
    result.sweep.sensitivity = compute_sensitivity(study, result.sweep.candidates);
  }
  return result;
}

}  // namespace drivesweep
