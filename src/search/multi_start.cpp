#include "drivesweep/search/multi_start.hpp"

#include <cstddef>
#include <span>

namespace drivesweep {

NloptProblem nlopt_problem_of(ContinuousProblem& problem) {
  NloptProblem nlopt;
  for (const ProblemVariable& v : problem.variables()) {
    nlopt.lower.push_back(v.lo);
    nlopt.upper.push_back(v.hi);
    nlopt.initial_step.push_back(0.1 * (v.hi - v.lo));
  }
  nlopt.objective = [&problem](std::span<const double> x) { return problem.value_at(x).f; };
  for (std::size_t i = 0; i < problem.constraints().size(); ++i) {
    nlopt.constraints.push_back(
        [&problem, i](std::span<const double> x) { return problem.value_at(x).g[i]; });
  }
  return nlopt;
}

std::vector<RunRecord> solve_from_starts(ContinuousProblem& problem, const NloptSettings& settings,
                                         const std::vector<StartPoint>& starts) {
  std::vector<RunRecord> runs;
  if (problem.infeasible()) return runs;
  if (problem.variables().empty()) {
    (void)problem.value_at({});
    return runs;
  }
  const NloptProblem nlopt = nlopt_problem_of(problem);
  problem.points().set_budget(settings.budget);
  problem.stop_on(settings.stop);  // a stop cuts a design's scenarios short
  for (std::size_t i = 0; i < starts.size(); ++i) {
    NloptSettings s = settings;
    s.seed = settings.seed + i;
    runs.push_back({starts[i].label, run_nlopt(nlopt, s, starts[i].x), std::nullopt});
    if (const auto& best = problem.points().best()) runs.back().best_objective = best->objective;
    if (runs.back().summary.interrupted) break;
    if (settings.budget != nullptr && settings.budget->exhausted()) break;
  }
  problem.points().set_budget(nullptr);
  return runs;
}

}  // namespace drivesweep
