// `drivesweep validate STUDY.json`: the study as understood, or every problem in it.

#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/lanes_switch.hpp"
#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/report/match_report.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/search_report.hpp"
#include "drivesweep/report/text_table.hpp"
#include "drivesweep/search/run_readiness.hpp"
#include "drivesweep/study/output_folder.hpp"
#include "drivesweep/study/study_description.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/study/uncertainty_description.hpp"
#include "drivesweep/sweep/grid.hpp"

namespace drivesweep::cli {
namespace {

struct ValidateOptions {
  std::string study;
  double max_designs = kDefaultMaxDesigns;
};

// Where run writes without --out, and why that is not the study's name when it is not.
// "shear-force.json: current_limit_a = 80, front_wheel_diameter_in = 2.5, ...": where the
// baseline comes from and its values of the parameters the study varies.
std::string describe_baseline(const Study& study) {
  std::string out =
      study.baseline->source.empty() ? "the study's parameters" : study.baseline->source;
  const char* separator = ": ";
  for (const ParameterInfo* p : varying_parameters(study)) {
    out +=
        separator + std::string(p->name) + " = " + format_value(study.baseline->design.*p->member);
    separator = ", ";
  }
  return out;
}

std::string describe_output_folder(const Study& study) {
  std::string why;
  if (study.output_folder != study.name) {
    const std::string name = describe_json_value(study.name);
    why = safe_folder_name(study.name).empty()
              ? "from the file's name: the study's name " + name + " gives no folder name; "
              : "from the name " + name +
                    ": letters, digits, '.', '_', '-' and non-ASCII characters only, inside this "
                    "folder; ";
  }
  return study.output_folder + "/ (" + why + "run --out DIR writes elsewhere)";
}

// An uncertain study's size in (design, scenario) pairs, where its time goes, and a warning
// past kLargeRunPairs.
void print_run_size(const Study& study) {
  const double designs = raw_grid_size(study);
  const double scenarios = study.uncertainty->scenario_count();
  const double pairs = designs * scenarios;
  std::cout << "Run size: at most " << format_value(pairs) << " (design, scenario) pairs ("
            << format_value(designs) << " raw designs x " << format_value(scenarios)
            << " scenarios; only the designs that meet the geometric constraints are judged "
               "in the scenarios)\n";
  if (pairs > kLargeRunPairs) {
    std::cerr << "warning: " << study.path << ": up to " << format_value(pairs)
              << " (design, scenario) pairs, more than " << format_value(kLargeRunPairs)
              << " (about 4 min on one core at 23 ns a pair, longer with Euler or the physical "
                 "model): fewer scenarios or a smaller grid run sooner\n";
  }
}

int run_validate(const ValidateOptions& o) {
  const Study study = load_study_file(o.study);
  check_ready_to_run(study, study.search, o.max_designs);
  print_warnings(study.warnings);
  std::cout << o.study << ": valid study \"" << study.name << "\"\n\n";
  TextTable axes{{"parameter", "values", "count"}, {}};
  for (const ParameterAxis& a : study.axes) {
    axes.rows.push_back({std::string(a.parameter->name), a.written,
                         a.same_as      ? std::string("linked")
                         : a.continuous ? std::string("continuous")
                                        : std::to_string(a.values.size())});
  }
  if (axes.rows.empty()) {
    std::cout << "Parameters: none set; every one takes the spec's Table 5 value.\n";
  } else {
    const bool physical = study.simulation.model == DriveModel::physical;
    std::cout << "Parameters set by the study (the others take the spec's Table 5 values"
              << (physical ? " or docs/physical-model.md's defaults" : "") << "):\n"
              << axes.to_console();
  }
  std::cout << "\nRaw grid: " << format_count(raw_grid_size(study), "design") << "\n"
            << "Simulation: " << describe_simulation(study) << "\n";
  if (study.simulation.match) {
    std::cout << "Match: " << describe_match(*study.simulation.match) << "\n";
  }
  std::cout << "Lanes: " << describe_lanes() << "\n"
            << "Objective: " << describe_objective(study) << "\n"
            << "Constraints:";
  const auto constraints = describe_constraints(study);
  if (constraints.empty()) std::cout << " none";
  std::cout << "\n";
  for (const std::string& c : constraints) std::cout << "  " << c << "\n";
  std::cout << "Output: "
            << (study.top == 1 ? "the best design"
                               : "the best " + std::to_string(study.top) + " designs")
            << "\n"
            << "Output folder: " << describe_output_folder(study) << "\n";
  if (study.baseline) std::cout << "Baseline: " << describe_baseline(study) << "\n";
  if (study.uncertainty) {
    const std::vector<std::string> lines = describe_uncertainty(study);
    std::cout << "Uncertainty: " << lines.front() << "\n";
    for (std::size_t i = 1; i < lines.size(); ++i) std::cout << "  " << lines[i] << "\n";
    print_run_size(study);
  }
  if (study.search == SearchMethod::nlopt) {
    std::cout << "Search: " << describe_search_settings(study.search_options) << "\n";
  }
  return kExitOk;
}

}  // namespace

void setup_validate(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Check a study file and show how it is read");
  sub->add_option("study", opts->study, "Study JSON")->required();
  sub->add_option("--max-designs", opts->max_designs, "Largest raw grid accepted (1e12)")
      ->check(kFinitePositive);
  sub->callback([opts, &exit_code] { exit_code = run_validate(*opts); });
}

}  // namespace drivesweep::cli
