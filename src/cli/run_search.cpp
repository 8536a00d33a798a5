#include "cli/run_search.hpp"

#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "drivesweep/report/output_set.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/results_files.hpp"
#include "drivesweep/search/search.hpp"
#include "drivesweep/search/search_report.hpp"
#include "drivesweep/study/study_description.hpp"

namespace drivesweep::cli {
namespace {

void print_counts(const Counts& c) {
  std::cout << "Designs: " << c.total << " raw, " << c.feasible << " feasible; rejected by "
            << "ride_height " << c.rejected(Verdict::ride_height) << ", wheel_speed_match "
            << c.rejected(Verdict::wheel_speed_match) << ", limits " << c.rejected(Verdict::limits)
            << ", unreachable " << c.rejected(Verdict::unreachable) << "\n";
}

}  // namespace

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

  OutputSet files(dir);  // replaced together, once every one is written
  files.write("results.csv", results_csv(study, result.sweep));
  files.write("results.json", search_results_json(study, result));
  files.write("report.md", search_report_markdown(study, result));
  files.commit();

  std::cout << study.name << ": " << describe_objective(study) << "\n"
            << search_console_summary(study, result);
  print_counts(result.sweep.counts);
  if (!result.sweep.candidates.empty()) {
    std::cout << "\n" << ranked_table(study, result.sweep, study.top).to_console();
  }
  std::cout << "\nWrote " << (dir / "results.csv").string() << ", results.json, report.md\n";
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
