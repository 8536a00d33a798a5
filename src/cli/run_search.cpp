#include "cli/run_search.hpp"

#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/run_summary.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/output_set.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/search_report.hpp"
#include "drivesweep/search/search.hpp"

namespace drivesweep::cli {

int run_nlopt_search(const Study& study, const std::filesystem::path& dir, double max_designs,
                     bool plots) {
  if (plots) {
    std::cerr << "warning: --plots: an NLopt search draws no plots (they need the designs of a "
                 "grid run); writing the tables only\n";
  }
  SearchRunOptions options;
  options.top = study.top;
  options.stop = &install_interrupt_flag();
  options.max_designs = max_designs;
  const SearchResult result = run_search(study, options);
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
  if (result.sweep.counts.feasible == 0) {
    const Binding b = result.optimizer.binding.value_or(Binding{});
    std::cerr << "no feasible design: " << describe_binding(b) << "\n";
    return kExitNothingFeasible;
  }
  return kExitOk;
}

}  // namespace drivesweep::cli
