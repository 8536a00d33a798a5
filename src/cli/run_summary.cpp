#include "cli/run_summary.hpp"

#include <iostream>

#include "drivesweep/report/ranked_table.hpp"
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

void print_run_summary(const Study& study, const SweepResult& result,
                       const std::string& method_lines, const std::filesystem::path& dir) {
  std::cout << study.name << ": " << describe_objective(study) << "\n" << method_lines;
  print_counts(result.counts);
  if (!result.candidates.empty()) {
    std::cout << "\n" << ranked_table(study, result, study.top).to_console();
  }
  std::cout << "\nWrote " << (dir / "results.csv").string() << ", results.json, report.md\n";
}

}  // namespace drivesweep::cli
