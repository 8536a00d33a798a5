// `drivesweep list parameters|metrics`: the names a study may use, from the tables the loader
// reads them with.

#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/report/text_table.hpp"

namespace drivesweep::cli {
namespace {

struct ListOptions {
  std::string what;
};

std::string default_text(const ParameterInfo& p) {
  const auto value = default_value(p);
  return value ? format_value(*value) : std::string("not set");
}

std::string parameter_list() {
  TextTable t{{"name", "unit", "allowed", "plausible", "default", "description"}, {}, true};
  for (const ParameterInfo& p : parameter_table()) {
    t.rows.push_back({std::string(p.name), p.unit.empty() ? "-" : std::string(p.unit),
                      describe_rule(p), describe_plausible_range(p), default_text(p),
                      std::string(p.description)});
  }
  return "Design parameters: the keys of a study's \"parameters\", of --set NAME=VALUE and of\n"
         "results.csv's columns. A value outside \"allowed\" is an error, outside \"plausible\" a\n"
         "warning; a parameter left out takes its default (the spec's Table 5).\n\n" +
         t.to_console();
}

std::string metric_list() {
  TextTable t{{"name", "unit", "description"}, {}, true};
  for (const MetricInfo& m : metric_table()) {
    t.rows.push_back({std::string(m.name), m.unit.empty() ? "-" : std::string(m.unit),
                      std::string(m.description)});
  }
  return "Metrics: what a design is ranked and limited by, in a study's \"objective\", \"limits\"\n"
         "and \"report\", and results.csv's columns; per side unless the name says robot.\n\n" +
         t.to_console();
}

int run_list(const ListOptions& o) {
  std::cout << (o.what == "parameters" ? parameter_list() : metric_list());
  return kExitOk;
}

}  // namespace

void setup_list(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ListOptions>();
  CLI::App* sub = app.add_subcommand(
      "list", "List the parameter or metric names, units, rules, defaults and descriptions");
  sub->add_option("what", opts->what, "parameters or metrics")
      ->required()
      ->check(CLI::IsMember({"parameters", "metrics"}));
  sub->callback([opts, &exit_code] { exit_code = run_list(*opts); });
}

}  // namespace drivesweep::cli
