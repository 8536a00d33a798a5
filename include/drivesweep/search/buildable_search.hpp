#pragma once
// The buildable designs of an NLopt search, found exactly. Every combination of the discrete
// axes is judged, but the parameters a geometric constraint fixes are looked up instead of
// enumerated (spec Section 4):
// - ride_height: d_b = d_f + 2 * offset (within the tolerance), so for each front wheel only
//   the rear wheels in that window are built (or the reverse when only the front varies);
// - wheel_speed_match, eq. (23): |K_front - K_rear| within the limit puts T_bp in a window
//   around T_bm r_bw / (G K_front), so only the rear driven pulleys in it are built.
// Every looked-up value is checked with the grid's own Evaluator, the designs skipped are
// counted under the constraint that rejects them, and only geometrically feasible designs cost
// a model evaluation. Discrete-only studies: each is evaluated exactly, so the best buildable
// design is the grid's own best (same counts, same ranking); designs that differ only in the
// rear driven pulley share one evaluation of the front-axle motion (no rear pulley inertia).
// Studies with continuous axes: for each combination NLopt optimises the continuous axes
// (ContinuousProblem, combination mode).

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/search/nlopt_runner.hpp"
#include "drivesweep/search/search_outcome.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// The run's evaluation (sweep/study_evaluation.hpp), by reference only: the report layer reads
// this header and must not reach the judges.
class StudyEvaluation;

// Hears the buildable enumeration's progress: the combinations built so far and how many there
// are.
using EnumerationObserver = std::function<void(std::uint64_t built, std::uint64_t total)>;

struct BuildableOptions {
  std::size_t top = 20;
  const std::atomic<bool>* stop = nullptr;
  NloptSettings nlopt;         // for the continuous axes, one run per combination (its budget
                               // shared by them all)
  std::optional<Design> hint;  // where those runs start (the relaxed optimum); else the centre
  // Every 256 combinations of the discrete axes: how many were built of how many there are (a
  // progress display for the enumeration, which spends none of the NLopt budget).
  EnumerationObserver progress;
  // Places (rank key, index) whose standing is counted: BuildableResult::ahead_of_places gives,
  // for each, the feasible designs that rank before it.
  std::vector<RankedIndex> count_ahead_of;
};

struct BuildableResult {
  Counts counts;                               // over every combination of the discrete axes
  std::vector<Candidate> candidates;           // best first; grid_index over the discrete axes
  std::vector<std::uint64_t> ahead_of_places;  // one per BuildableOptions::count_ahead_of
  std::uint64_t model_evaluations = 0;         // compute_metrics calls
  std::uint64_t designs_judged = 0;            // buildable designs judged against every constraint
  std::uint64_t designs_checked = 0;           // combinations built (geometric checks, no model)
  std::uint64_t continuous_runs = 0;
  std::array<std::uint64_t, kTerminationCount> terminations{};  // of those runs, by Termination
  std::vector<Elimination> lookups;  // parameters looked up instead of enumerated
  bool interrupted = false;
  bool budget_spent = false;  // the NLopt runs spent the evaluation budget: stopped there
};

// How many combinations search_buildable builds before its lookups: the product of the sizes
// of the discrete axes that are enumerated (for the --max-designs check).
[[nodiscard]] double buildable_combinations(const StudyEvaluation& evaluation,
                                            const SearchSpace& space);

// Judged by the run's evaluation (of the study the space was built from). Precondition:
// check_ready_to_run(study, SearchMethod::nlopt, ...) passed.
[[nodiscard]] BuildableResult search_buildable(const StudyEvaluation& evaluation,
                                               const SearchSpace& space,
                                               const BuildableOptions& options);

}  // namespace drivesweep
