#pragma once
// `"search": {"method": "nlopt"}`: the best design under a study's constraints without its
// grid. Two answers, both re-checked with the grid's Evaluator:
// - the relaxed continuous optimum: every varying parameter continuous over its range (tooth
//   counts too), so that no part choice can do better (as far as the multistart finds the
//   relaxation's global optimum);
// - the best buildable design (the first candidate), found exactly by search_buildable: for
//   discrete-only studies the very design a grid run ranks first, at a fraction of the model
//   evaluations; with continuous axes, the best over the discrete combinations, NLopt
//   optimising the continuous axes of each.
// Every NLopt run of a search draws from one budget, the study's max_evaluations; the search
// stops where it is spent.
// Runs are deterministic: the same study and seed give the same result, byte for byte.

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/search/buildable_search.hpp"
#include "drivesweep/search/evaluation_budget.hpp"
#include "drivesweep/search/nlopt_runner.hpp"
#include "drivesweep/search/run_readiness.hpp"
#include "drivesweep/search/search_outcome.hpp"
#include "drivesweep/study/search_options.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

class StudyEvaluation;

enum class SearchStrategy {
  discrete,    // every varying parameter discrete: exact buildable search + relaxation bound
  mixed,       // both: NLopt on the continuous axes of each discrete combination
  continuous,  // every varying parameter continuous: the relaxation is the problem
};
[[nodiscard]] std::string_view to_string(SearchStrategy s) noexcept;

struct SearchVariable {
  const ParameterInfo* parameter = nullptr;
  bool continuous = false;  // false: a discrete axis relaxed to its range
  double lo = 0, hi = 0;
  std::size_t count = 0;  // discrete: how many buildable values
};

struct OptimizerReport {
  SearchOptions options;
  SearchStrategy strategy = SearchStrategy::discrete;
  std::vector<SearchVariable> variables;  // of the relaxation
  std::vector<Elimination> eliminations;  // in the relaxation
  std::vector<Elimination> lookups;       // in the buildable search
  std::vector<std::string> constraints;   // NLopt's, in the relaxation
  std::vector<RunRecord> relaxation_runs;
  std::size_t best_run = 0;  // the run that found the relaxed optimum
  std::uint64_t relaxation_evaluations = 0;
  std::uint64_t buildable_evaluations = 0;
  std::uint64_t recheck_evaluations = 0;  // the final Evaluator re-checks
  std::uint64_t designs_judged = 0;       // buildable designs (or combinations) judged
  std::uint64_t designs_checked = 0;      // geometric checks, no model
  std::uint64_t combination_runs = 0;
  std::uint64_t budget = 0;        // max_evaluations: what every NLopt run of the search drew from
  std::uint64_t budget_spent = 0;  // objective evaluations the NLopt runs made
  bool buildable_cut_short = false;  // the budget ran out before every combination was judged
  std::array<std::uint64_t, kTerminationCount> combination_terminations{};
  std::optional<SearchPoint> relaxed_optimum;  // re-checked feasible
  std::optional<Binding> binding;              // when no buildable design is feasible
  double raw_grid_size = 0;                    // of the discrete axes
  std::uint64_t raw_grid = 0;                  // the same, exactly

  [[nodiscard]] bool budget_reached() const noexcept { return budget_spent >= budget; }
  [[nodiscard]] std::uint64_t model_evaluations() const noexcept {
    return relaxation_evaluations + buildable_evaluations + recheck_evaluations;
  }
  // Of the relaxation run that found the optimum (or of the first run); none without a run.
  [[nodiscard]] std::optional<Termination> termination() const noexcept;
  // Why relaxed_optimum is not shown as a bound ("run 2 (seeded 1) ended maxeval_reached", "the
  // search was interrupted"); nullopt when every relaxation run converged (a tolerance, a stop
  // value or a round-off limited success), which is when it is one.
  [[nodiscard]] std::optional<std::string> not_a_bound() const;
};

struct SearchResult {
  SweepResult sweep;  // counts and candidates as a grid run gives them; candidates[0] is the best
                      // buildable design
  OptimizerReport optimizer;
};

struct SearchRunOptions {
  std::size_t top = 20;
  const std::atomic<bool>* stop = nullptr;  // Ctrl-C: NLopt is force-stopped, results kept
  double max_designs = kDefaultMaxDesigns;  // the most buildable combinations (--max-designs)
  EvaluationBudget::Observer progress;  // after every NLopt evaluation: spent, budget, best so far
  EnumerationObserver enumeration_progress;  // the buildable enumeration's combinations built
};

// The NLopt search, whatever the study's "search" says. Throws InputError first unless the
// study is ready for it (check_ready_to_run with options.max_designs).
[[nodiscard]] SearchResult run_search(const Study& study, const SearchRunOptions& options);
// The same with the run's judges built once by the caller, who has made the readiness check
// with them (the run command, before it makes the output folder).
[[nodiscard]] SearchResult run_search(const StudyEvaluation& evaluation,
                                      const SearchRunOptions& options);

}  // namespace drivesweep
