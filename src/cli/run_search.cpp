#include "cli/run_search.hpp"

#include <cstdint>
#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress_bar.hpp"
#include "cli/run_summary.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/output_set.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/search_report.hpp"
#include "drivesweep/search/search.hpp"

namespace drivesweep::cli {
namespace {

// The progress line's note: "best time_to_distance_s 1.0143647", or that there is none yet.
std::string best_so_far(const Study& study, const EvaluationBudget& budget) {
  if (!budget.best()) return "no feasible design yet";
  return "best " + statistic_label(study.objective->statistic, to_string(study.objective->metric)) +
         " " + format_cell(*budget.best(), 8);
}

}  // namespace

int run_nlopt_search(const StudyEvaluation& evaluation, const std::filesystem::path& dir,
                     double max_designs, bool plots, bool html, bool progress) {
  const Study& study = evaluation.study();
  if (plots) {
    std::cerr << "warning: --plots: an NLopt search draws no plots (they need the designs of a "
                 "grid run); writing the tables only\n";
  }
  if (html) {
    std::cerr << "warning: --html: an NLopt search writes no report.html (its charts need the "
                 "designs of a grid run); writing the tables only\n";
  }
  SearchRunOptions options;
  options.top = study.top;
  options.stop = &install_interrupt_flag();
  options.max_designs = max_designs;
  // One line at a time, each timed from its own start: the buildable enumeration's combinations
  // (which spend no NLopt evaluation) until the first evaluation, then the evaluations spent.
  std::optional<ProgressBar> combinations_bar, evaluations_bar;
  options.enumeration_progress = [&](std::uint64_t built, std::uint64_t total) {
    if (evaluations_bar) return;
    if (!combinations_bar) combinations_bar.emplace(total, progress, "combinations");
    if (combinations_bar->due()) combinations_bar->update(built);
  };
  options.progress = [&](const EvaluationBudget& budget) {
    if (!evaluations_bar) {
      combinations_bar.reset();  // cleared from the terminal
      evaluations_bar.emplace(static_cast<std::uint64_t>(study.search_options.max_evaluations),
                              progress, "evaluations");
    }
    if (evaluations_bar->due()) evaluations_bar->update(budget.spent(), best_so_far(study, budget));
  };
  const SearchResult result = run_search(evaluation, options);
  combinations_bar.reset();
  evaluations_bar.reset();
  const DesignReview review = make_design_review(study, result.sweep);

  OutputSet files(dir);  // replaced together, once every one is written
  files.write("results.csv", results_csv(study, result.sweep));
  files.write("results.json", search_results_json(study, result, review));
  files.write("report.md", search_report_markdown(study, result, review));
  files.commit();

  print_run_summary(study, result.sweep, search_console_summary(study, result), dir);
  if (result.sweep.interrupted) {
    std::cerr << "interrupted: the search stopped early; the results cover what it found\n";
    return kExitInterrupted;
  }
  if (result.sweep.counts.feasible == 0 && result.optimizer.buildable_cut_short) {
    std::cerr << "no feasible design found before the evaluation budget (max_evaluations "
              << result.optimizer.budget << ") was spent\n";
    return kExitNothingFeasible;
  }
  if (result.sweep.counts.feasible == 0) {
    const Binding b = result.optimizer.binding.value_or(Binding{});
    std::cerr << "no feasible design: " << describe_binding(b) << "\n";
    return kExitNothingFeasible;
  }
  return kExitOk;
}

}  // namespace drivesweep::cli
