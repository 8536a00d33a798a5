#include "study/report_section.hpp"
#include "study/metric_name.hpp"

#include <array>
#include <cmath>
#include <set>
#include <string_view>
#include <vector>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/io/suggest.hpp"

namespace drivesweep {
namespace {

using nlohmann::json;

class ReportReader {
 public:
  ReportReader(const std::string& path, const MetricInputs& given, Study& study, Diagnostics& diag)
      : path_(path), given_(given), study_(study), diag_(diag) {}

  void read(const json& report) {
    if (!check_keys(report, "/report", {"pareto", "sensitivity", "plots"})) return;
    if (auto it = report.find("pareto"); it != report.end()) read_pareto(*it);
    if (auto it = report.find("sensitivity"); it != report.end()) read_sensitivity(*it);
    if (auto it = report.find("plots"); it != report.end()) read_plots(*it);
  }

 private:
  void error(const std::string& pointer, const std::string& what) {
    diag_.add(path_ + ": " + pointer + what);
  }
  void value_error(const std::string& pointer, const json& v, const std::string& rule) {
    error(pointer, " = " + describe_json_value(v) + "; " + rule);
  }

  // Unknown keys are errors with the closest allowed key as a hint; false if not an object.
  bool check_keys(const json& obj, const std::string& pointer,
                  std::initializer_list<std::string_view> allowed) {
    if (!obj.is_object()) {
      value_error(pointer, obj, "must be an object");
      return false;
    }
    const std::vector<std::string_view> candidates(allowed);
    for (const auto& [key, value] : obj.items()) {
      bool known = false;
      for (auto a : candidates) known = known || a == key;
      if (!known) {
        error(pointer + "/" + escape_pointer_token(key),
              ": unknown key" + did_you_mean(key, candidates));
      }
    }
    return true;
  }

  // --- "pareto": [{"minimize": METRIC} | {"maximize": METRIC}, ...], at least two ----------
  void read_pareto(const json& v) {
    const std::string at = "/report/pareto";
    if (!v.is_array()) {
      value_error(at, v, "must be a list of {\"minimize\": METRIC} or {\"maximize\": METRIC}");
      return;
    }
    if (v.size() < 2) {
      value_error(at, v,
                  "needs at least two metrics (a front over one metric is the ranked table)");
      return;
    }
    std::vector<ParetoMetric> metrics;
    std::set<Metric> seen;
    bool ok = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto m = read_pareto_metric(v[i], at + "/" + std::to_string(i));
      if (m && !seen.insert(m->metric).second) {
        value_error(at + "/" + std::to_string(i), v[i],
                    "the metric appears twice; list each metric once");
        ok = false;
      } else if (m) {
        metrics.push_back(*m);
      } else {
        ok = false;
      }
    }
    if (ok) study_.report.pareto = std::move(metrics);
  }

  std::optional<ParetoMetric> read_pareto_metric(const json& item, const std::string& at) {
    if (!check_keys(item, at, {"minimize", "maximize"})) return std::nullopt;
    const auto minimize = item.find("minimize");
    const auto maximize = item.find("maximize");
    const bool has_min = minimize != item.end();
    const bool has_max = maximize != item.end();
    if (has_min == has_max) {
      value_error(at, item, "give exactly one of \"minimize\" or \"maximize\" with a metric name");
      return std::nullopt;
    }
    const std::string pointer = at + (has_min ? "/minimize" : "/maximize");
    const auto metric = read_metric(has_min ? *minimize : *maximize, pointer);
    if (!metric || !metric_needs_met(*metric, pointer)) return std::nullopt;
    return ParetoMetric{*metric, has_max};
  }

  std::optional<Metric> read_metric(const json& v, const std::string& pointer) {
    std::string rule;
    const auto m = metric_from_json(v, rule);
    if (!m) value_error(pointer, v, rule);
    return m;
  }

  bool metric_needs_met(Metric m, const std::string& pointer) {
    const std::string need = unmet_need(m, given_);
    if (need.empty()) return true;
    error(pointer, ": " + need);
    return false;
  }

  // --- "sensitivity": {PARAMETER: [low, high], ...} ----------------------------------------
  void read_sensitivity(const json& v) {
    const std::string at = "/report/sensitivity";
    if (!v.is_object()) {
      value_error(at, v, "must be an object {PARAMETER: [low, high], ...}");
      return;
    }
    if (v.empty()) {
      error(at, ": empty; name at least one parameter, e.g. \"friction_coefficient\": [0.7, 1.1]");
      return;
    }
    std::vector<std::string_view> names;
    for (const auto& p : parameter_table()) names.push_back(p.name);
    std::vector<SensitivityRange> ranges;
    for (const auto& [key, value] : v.items()) {
      const std::string pointer = at + "/" + escape_pointer_token(key);
      const ParameterInfo* info = find_parameter(key);
      if (info == nullptr) {
        error(pointer, ": unknown parameter" + did_you_mean(key, names));
        continue;
      }
      if (auto range = read_range(*info, value, pointer)) ranges.push_back(*range);
    }
    // parameter_table order, whatever the order of the file's keys.
    for (const ParameterInfo& p : parameter_table()) {
      for (const SensitivityRange& r : ranges) {
        if (r.parameter == &p) study_.report.sensitivity.push_back(r);
      }
    }
  }

  std::optional<SensitivityRange> read_range(const ParameterInfo& info, const json& v,
                                             const std::string& pointer) {
    if (!v.is_array() || v.size() != 2) {
      value_error(pointer, v, "must be [low, high], two numbers");
      return std::nullopt;
    }
    SensitivityRange r{&info, 0, 0};
    bool ok = read_value(info, v[0], pointer + "/0", r.low);
    ok = read_value(info, v[1], pointer + "/1", r.high) && ok;
    if (!ok) return std::nullopt;
    if (!(r.low < r.high)) {
      value_error(pointer, v, "low must be < high");
      return std::nullopt;
    }
    if (!held_fixed(info, pointer)) return std::nullopt;
    return r;
  }

  bool read_value(const ParameterInfo& info, const json& v, const std::string& pointer,
                  double& out) {
    if (!v.is_number()) {
      value_error(pointer, v, "must be a number");
      return false;
    }
    out = v.get<double>();
    const std::string rule = parameter_rule_violation(info, out);
    if (rule.empty()) return true;
    value_error(pointer, v, rule + " (the physical range of " + std::string(info.name) + ")");
    return false;
  }

  // One-at-a-time changes need a parameter that has one value in every design: not swept, and
  // neither the source nor the target of a same_as link (changing one would break the link).
  bool held_fixed(const ParameterInfo& info, const std::string& pointer) {
    const ParameterAxis* axis = study_.axis(&info);
    std::string why;
    if (axis != nullptr && axis->values.size() > 1) why = "is swept by the study";
    if (axis != nullptr && axis->same_as != nullptr) why = "is linked by same_as";
    for (const ParameterAxis& a : study_.axes) {
      if (a.same_as == &info) why = "is the source of a same_as link";
    }
    if (why.empty()) return true;
    error(pointer, ": " + std::string(info.name) + " " + why +
                       "; sensitivity takes a parameter the study holds fixed");
    return false;
  }

  // --- "plots": true | false ---------------------------------------------------------------
  void read_plots(const json& v) {
    if (v.is_boolean()) {
      study_.report.plots = v.get<bool>();
    } else {
      value_error("/report/plots", v, "must be true or false");
    }
  }

  const std::string& path_;
  const MetricInputs& given_;
  Study& study_;
  Diagnostics& diag_;
};

}  // namespace

void read_report_section(const json& report, const std::string& path, const MetricInputs& given,
                         Study& study, Diagnostics& diag) {
  ReportReader(path, given, study, diag).read(report);
}

}  // namespace drivesweep
