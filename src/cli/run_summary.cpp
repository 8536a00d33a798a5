#include "cli/run_summary.hpp"

#include <iostream>

#include "drivesweep/report/baseline_report.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/robust_report.hpp"
#include "drivesweep/report/tie_report.hpp"
#include "drivesweep/study/study_description.hpp"

namespace drivesweep::cli {
namespace {

// Each design once, under the first constraint it fails; the limits also one by one.
void print_counts(const Study& study, const SweepResult& result) {
  const Counts& c = result.counts;
  if (result.interrupted) {
    std::cout << "Interrupted: " << c.evaluated() << " of " << c.total
              << " designs evaluated; the counts and the ranking cover those\n";
  }
  std::cout << "Designs: " << c.total << " raw, " << c.feasible << " feasible; rejected by "
            << "ride_height " << c.rejected(Verdict::ride_height) << ", wheel_speed_match "
            << c.rejected(Verdict::wheel_speed_match);
  if (study.constraints.belts) std::cout << ", belt " << c.rejected(Verdict::belt);
  if (study.constraints.weight) std::cout << ", weight " << c.rejected(Verdict::weight);
  std::cout << ", limits " << c.rejected(Verdict::limits);
  for (std::size_t i = 0; i < c.by_limit.size(); ++i) {
    std::cout << (i == 0 ? " (" : ", ") << rejection_name(study, {Verdict::limits, i}) << ": "
              << c.by_limit[i] << (i + 1 == c.by_limit.size() ? ")" : "");
  }
  std::cout << ", unreachable " << c.rejected(Verdict::unreachable) << "\n";
}

}  // namespace

void print_run_summary(const Study& study, const SweepResult& result,
                       const std::string& method_lines, const std::filesystem::path& dir) {
  std::cout << study.name << ": " << describe_objective(study) << "\n" << method_lines;
  print_counts(study, result);
  if (!result.candidates.empty()) {
    std::cout << "\n"
              << robust_console_note(study) << ranked_table(study, result, study.top).to_console();
    if (const std::string tie = tie_sentence(study, result); !tie.empty()) {
      std::cout << "Ties: " << tie << "\n";
    }
  }
  std::cout << baseline_console(study, result);
  std::cout << "\nWrote " << (dir / "results.csv").string() << ", results.json, report.md\n";
}

}  // namespace drivesweep::cli
