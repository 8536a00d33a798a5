#include "cli/design_input.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/name_hint.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/io/template_reader.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/validation.hpp"
#include "drivesweep/study/battery_limit_rule.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/grid.hpp"

namespace drivesweep::cli {
namespace {

DesignInput from_study(Study study, const std::vector<std::string>& may_be_interval) {
  Diagnostics diag;
  std::vector<std::pair<const ParameterInfo*, ValueRange>> intervals;
  std::erase_if(study.axes, [&](const ParameterAxis& axis) {
    const bool taken = axis.continuous && std::find(may_be_interval.begin(), may_be_interval.end(),
                                                    axis.parameter->name) != may_be_interval.end();
    if (taken) {
      intervals.push_back({axis.parameter, {axis.from, axis.to}});
      study.base.*(axis.parameter->member) = 0.5 * (axis.from + axis.to);
    }
    return taken;
  });
  for (const ParameterAxis& axis : study.axes) {
    if (axis.same_as == nullptr && (axis.values.size() != 1 || axis.continuous)) {
      diag.add(study.path + ": /parameters/" + std::string(axis.parameter->name) + " = " +
               axis.written + "; simulate takes one design: give a single value (sweeps belong " +
               "to `drivesweep run`)");
    }
  }
  diag.throw_if_any();
  DesignInput in;
  in.source = study.path;
  in.name = study.name;
  in.design = Grid(study).design_at(0);
  in.settings = study.simulation;
  in.match = study.match;
  in.distance_m = study.distance_m;
  in.warnings = study.warnings;
  in.intervals = std::move(intervals);
  return in;
}

}  // namespace

bool is_template_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto first = s.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first != std::string::npos && (s[first] == '{' || s[first] == '[')) return false;
  return looks_like_template(s);
}

DesignInput load_design_input(const std::optional<std::string>& file) {
  return load_design_input(file, {});
}

DesignInput load_design_input(const std::optional<std::string>& file,
                              const std::vector<std::string>& may_be_interval) {
  if (!file) {
    DesignInput in;
    in.source = "built-in default (spec Table 5)";
    in.name = "shear-force";
    in.settings.method = Method::euler;  // the calculator's own design: its integrator
    return in;
  }
  if (is_template_file(*file)) {
    const TemplateContents t = read_template(*file);
    DesignInput in;
    in.source = *file;
    in.name = default_study_name(*file);
    in.design = t.design;
    in.settings = t.settings;
    in.warnings = t.warnings;
    return in;
  }
  return from_study(load_study_file(*file), may_be_interval);
}

void apply_overrides(DesignInput& input, const std::vector<std::string>& assignments) {
  Diagnostics diag;
  std::vector<std::string> given;  // the assignments read so far
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) {
      diag.add("--set " + a + ": expected NAME=VALUE");
      continue;
    }
    const std::string name = a.substr(0, eq);
    const std::string text = a.substr(eq + 1);
    const ParameterInfo* p = find_parameter(name);
    if (p == nullptr) {
      diag.add("--set " + a + ": unknown parameter \"" + name + "\"" +
               unknown_name_hint(name, NameKind::parameter));
      continue;
    }
    const auto earlier = std::find_if(given.begin(), given.end(), [&](const std::string& g) {
      return g.starts_with(name + "=");
    });
    if (earlier != given.end()) {
      diag.add("--set " + a + ": " + name + " is set twice (--set " + *earlier + " and --set " + a +
               "); give it once");
      continue;
    }
    given.push_back(a);
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
      diag.add("--set " + a + ": \"" + text + "\" is not a number");
      continue;
    }
    if (std::string rule = parameter_rule_violation(*p, value); !rule.empty()) {
      diag.add("--set " + a + ": " + name + " " + rule);
      continue;
    }
    if (std::string rule = model_rule_violation(input.settings.model, *p); !rule.empty()) {
      diag.add("--set " + a + ": " + name + " " + rule);
      continue;
    }
    if (std::string why = implausibility(*p, value); !why.empty()) {
      input.warnings.push_back("--set " + a + ": " + why);
    }
    if (value == 0.0) value = 0.0;  // -0 is 0: never a "-0" in an output file
    input.design.*p->member = value;
  }
  diag.throw_if_any();
  // The rules between parameters (a battery limit that leaves the pack a voltage).
  if (assignments.empty()) return;
  const Design& d = input.design;
  for (const RangeProblem& p : validate(d, input.settings.model)) {
    const std::string rule =
        p.rule == kBatteryLimitRule
            ? battery_limit_rule(d.battery_voltage_v, d.motors_per_side, d.battery_resistance_ohm)
            : p.rule;
    diag.add(input.source + ": " + p.field + " = " + format_value(p.value) + "; " + rule +
             " (with --set)");
  }
  diag.throw_if_any();
}

}  // namespace drivesweep::cli
