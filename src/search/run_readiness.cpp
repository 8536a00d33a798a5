#include "drivesweep/search/run_readiness.hpp"

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/search/buildable_search.hpp"
#include "drivesweep/search/continuous_problem.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/study/nlopt_algorithms.hpp"
#include "drivesweep/sweep/grid_readiness.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"

namespace drivesweep {
namespace {

std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string list(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

void check_algorithm(const Study& study, const ContinuousProblem& relaxation, std::size_t dimension,
                     Diagnostics& diag) {
  const SearchOptions& o = study.search_options;
  const AlgorithmInfo* a = find_algorithm(o.algorithm);
  if (a == nullptr) return;  // reported by the loader
  const std::string at = study.path + ": /search/algorithm = " + quoted(o.algorithm) + "; ";
  std::vector<std::string> constraints;
  for (const ProblemConstraint& c : relaxation.constraints()) constraints.push_back(c.description);
  if (!constraints.empty() && !a->takes_constraints) {
    diag.add(at + "cannot take constraints, and this search gives NLopt " +
             std::to_string(constraints.size()) + " (" + list(constraints) +
             "); use one that can: " + algorithm_names(true) + " (with a local_algorithm)");
  }
  if (dimension < a->min_dimension) {
    diag.add(at + "needs at least " + std::to_string(a->min_dimension) +
             " variables, and this search has " + std::to_string(dimension) + "; use LN_BOBYQA");
  }
  const AlgorithmInfo* local = find_algorithm(o.local_algorithm);
  if (a->needs_local && local != nullptr && dimension < local->min_dimension) {
    diag.add(study.path + ": /search/local_algorithm = " + quoted(o.local_algorithm) +
             "; needs at least " + std::to_string(local->min_dimension) +
             " variables, and this search has " + std::to_string(dimension) + "; use LN_BOBYQA");
  }
}

// The smallest problem NLopt gets: the relaxation, or one combination's continuous axes.
std::size_t smallest_dimension(const StudyEvaluation& evaluation, const SearchSpace& space,
                               const ContinuousProblem& relaxation) {
  if (!space.has_continuous() || !space.has_discrete()) return relaxation.dimension();
  Design first = space.base();
  for (const SpaceAxis& a : space.axes()) {
    if (!a.continuous) first.*a.parameter->member = a.values.front();
  }
  space.apply_links(first);
  const ContinuousProblem combination(evaluation, space, ContinuousProblem::Mode::combination,
                                      first);
  if (combination.infeasible() || combination.dimension() == 0) return relaxation.dimension();
  return std::min(relaxation.dimension(), combination.dimension());
}

std::string eliminated_names(const ContinuousProblem& p) {
  std::vector<std::string> names;
  for (const Elimination& e : p.eliminations()) {
    names.push_back(std::string(e.parameter->name) + " by " + std::string(to_string(e.by)));
  }
  return list(names);
}

void check_search_ready(const StudyEvaluation& evaluation, double max_combinations) {
  const Study& study = evaluation.study();
  Diagnostics diag;
  if (!study.objective) {
    diag.add(study.path + ": /objective: missing; a search optimises an objective, e.g. " +
             "{\"minimize\": \"time_to_distance_s\", \"distance_ft\": 16}");
  }
  const ReportOptions& report = study.report;
  if (!report.pareto.empty() || !report.sensitivity.empty() || report.plots || report.html) {
    diag.add(study.path +
             ": /report: the Pareto front, sensitivity table and plots are built from a grid "
             "run's feasible designs, which an NLopt search does not visit; drop \"report\" "
             "or use \"search\": {\"method\": \"grid\"}");
  }
  diag.throw_if_any();

  const SearchSpace space(study);
  const std::string use_grid = "; use \"search\": {\"method\": \"grid\"} (or simulate one design)";
  if (space.axes().empty()) {
    diag.add(study.path +
             ": /parameters: nothing to optimise: no parameter is a continuous interval "
             "{\"from\", \"to\"} or has more than one value" +
             use_grid);
    diag.throw_if_any();
  }
  const ContinuousProblem relaxation(evaluation, space, ContinuousProblem::Mode::relaxation,
                                     space.base());
  if (relaxation.dimension() == 0 && !relaxation.infeasible()) {
    diag.add(study.path + ": /parameters: nothing left to optimise: every varying parameter is " +
             "fixed by a constraint (" + eliminated_names(relaxation) + ")" + use_grid);
    diag.throw_if_any();
  }
  if (space.discrete_size() > kMaxIndexableDesigns) {
    diag.add(study.path + ": /parameters: the discrete axes have " +
             format_significant(space.discrete_size(), 4) +
             " combinations, more than a 64-bit grid index holds; make an axis continuous");
  }
  const double combinations = buildable_combinations(evaluation, space);
  if (combinations > max_combinations) {
    diag.add(study.path + ": /parameters: the buildable search enumerates " +
             format_significant(combinations, 4) + " combinations, more than --max-designs (" +
             format_significant(max_combinations, 4) +
             "); make an axis continuous, coarsen a step, or raise --max-designs");
  }
  if (!relaxation.infeasible()) {
    check_algorithm(study, relaxation, smallest_dimension(evaluation, space, relaxation), diag);
  }
  diag.throw_if_any();
}

}  // namespace

void check_ready_to_run(const Study& study, SearchMethod method, double max_designs) {
  check_ready_to_run(StudyEvaluation(study), method, max_designs);
}

void check_ready_to_run(const StudyEvaluation& evaluation, SearchMethod method,
                        double max_designs) {
  if (method == SearchMethod::nlopt) {
    check_search_ready(evaluation, max_designs);  // continuous axes are what an optimiser needs
  } else {
    check_grid_ready(evaluation.study(), max_designs);
  }
}

}  // namespace drivesweep
