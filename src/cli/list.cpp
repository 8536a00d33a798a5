// `drivesweep list parameters|metrics [NAME...]`: the names a study may use, from the tables the
// loader reads them with; with names, only their rows, in the order given.

#include <algorithm>
#include <iostream>
#include <span>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/name_hint.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/report/text_table.hpp"

namespace drivesweep::cli {
namespace {

struct ListOptions {
  std::string what;
  std::vector<std::string> names;  // empty: every row
};

// The rows of `table` that `names` name, in their order (every row when `names` is empty). A name
// not in the table is a problem naming it and the closest name.
template <typename Info>
std::vector<const Info*> chosen_rows(std::span<const Info> table,
                                     const std::vector<std::string>& names, NameKind kind) {
  std::vector<const Info*> rows;
  if (names.empty()) {
    for (const Info& row : table) rows.push_back(&row);
    return rows;
  }
  const std::string what = kind == NameKind::parameter ? "parameters" : "metrics";
  const std::string rule = kind == NameKind::parameter ? "unknown parameter" : "not a metric";
  Diagnostics diag;
  for (const std::string& name : names) {
    const auto found =
        std::find_if(table.begin(), table.end(), [&](const Info& row) { return row.name == name; });
    if (found == table.end()) {
      diag.add("list " + what + " " + name + ": " + rule + unknown_name_hint(name, kind));
    } else {
      rows.push_back(&*found);
    }
  }
  diag.throw_if_any();
  return rows;
}

std::string default_text(const ParameterInfo& p) {
  const auto value = default_value(p);
  return value ? format_value(*value) : std::string("not set");
}

std::string parameter_list(const std::vector<std::string>& names) {
  TextTable t{{"name", "unit", "allowed", "plausible", "default", "description"}, {}, true};
  for (const ParameterInfo* row : chosen_rows(parameter_table(), names, NameKind::parameter)) {
    const ParameterInfo& p = *row;
    t.rows.push_back({std::string(p.name), p.unit.empty() ? "-" : std::string(p.unit),
                      describe_rule(p), describe_plausible_range(p), default_text(p),
                      std::string(p.description)});
  }
  return "Design parameters: the keys of a study's \"parameters\", of --set NAME=VALUE and of\n"
         "results.csv's columns. A value outside \"allowed\" is an error, outside \"plausible\" a\n"
         "warning; a parameter left out takes its default (the spec's Table 5).\n\n" +
         t.to_console();
}

std::string metric_list(const std::vector<std::string>& names) {
  TextTable t{{"name", "unit", "description"}, {}, true};
  for (const MetricInfo* row : chosen_rows(metric_table(), names, NameKind::metric)) {
    const MetricInfo& m = *row;
    t.rows.push_back({std::string(m.name), m.unit.empty() ? "-" : std::string(m.unit),
                      std::string(m.description)});
  }
  return "Metrics: what a design is ranked and limited by, in a study's \"objective\", \"limits\"\n"
         "and \"report\", and results.csv's columns; per side unless the name says robot.\n\n" +
         t.to_console();
}

int run_list(const ListOptions& o) {
  std::cout << (o.what == "parameters" ? parameter_list(o.names) : metric_list(o.names));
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
  sub->add_option("names", opts->names, "Only these names' rows (default: every name)");
  sub->callback([opts, &exit_code] { exit_code = run_list(*opts); });
}

}  // namespace drivesweep::cli
