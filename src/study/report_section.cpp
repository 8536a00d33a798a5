#include "study/report_section.hpp"

#include <set>
#include <string_view>
#include <vector>

namespace drivesweep {
namespace {

class ReportReader {
 public:
  ReportReader(const MetricInputs& given, Study& study) : given_(given), study_(study) {}

  void read(const JsonField& report) {
    if (!report.check_keys({"pareto", "sensitivity", "plots", "html"})) return;
    if (const auto v = report.member("pareto")) read_pareto(*v);
    if (const auto v = report.member("sensitivity")) read_sensitivity(*v);
    if (const auto v = report.member("plots")) read_plots(*v);
    if (const auto v = report.member("html")) read_html(*v);
  }

 private:
  // --- "pareto": [{"minimize": METRIC} | {"maximize": METRIC}, ...], at least two ----------
  void read_pareto(const JsonField& v) {
    if (!v.json().is_array()) {
      v.value_problem("must be a list of {\"minimize\": METRIC} or {\"maximize\": METRIC}");
      return;
    }
    if (v.json().size() < 2) {
      v.value_problem("needs at least two metrics (a front over one metric is the ranked table)");
      return;
    }
    std::vector<ParetoMetric> metrics;
    std::set<Metric> seen;
    bool ok = true;
    for (const JsonField& item : v.elements()) {
      const auto m = read_pareto_metric(item);
      if (m && !seen.insert(m->metric).second) {
        item.value_problem("the metric appears twice; list each metric once");
        ok = false;
      } else if (m) {
        metrics.push_back(*m);
      } else {
        ok = false;
      }
    }
    if (ok) study_.report.pareto = std::move(metrics);
  }

  std::optional<ParetoMetric> read_pareto_metric(const JsonField& item) const {
    if (!item.check_keys({"minimize", "maximize"})) return std::nullopt;
    const auto minimize = item.member("minimize");
    const auto maximize = item.member("maximize");
    if (minimize.has_value() == maximize.has_value()) {
      item.value_problem("give exactly one of \"minimize\" or \"maximize\" with a metric name");
      return std::nullopt;
    }
    const JsonField& name = minimize ? *minimize : *maximize;
    const auto metric = name.metric();
    if (!metric) return std::nullopt;
    if (const std::string need = unmet_need(*metric, given_); !need.empty()) {
      name.problem(need);
      return std::nullopt;
    }
    return ParetoMetric{*metric, maximize.has_value()};
  }

  // --- "sensitivity": {PARAMETER: [low, high], ...} ----------------------------------------
  void read_sensitivity(const JsonField& v) {
    if (!v.expect_object("must be an object {PARAMETER: [low, high], ...}")) return;
    if (v.json().empty()) {
      v.problem("empty; name at least one parameter, e.g. \"friction_coefficient\": [0.7, 1.1]");
      return;
    }
    std::vector<SensitivityRange> ranges;
    v.for_each_parameter([&](const ParameterInfo& info, const JsonField& value) {
      const std::string rule = model_rule_violation(study_.simulation.model, info);
      if (!rule.empty()) {
        value.value_problem(rule);
      } else if (auto range = read_range(info, value)) {
        ranges.push_back(*range);
      }
    });
    // parameter_table order, whatever the order of the file's keys.
    for (const ParameterInfo& p : parameter_table()) {
      for (const SensitivityRange& r : ranges) {
        if (r.parameter == &p) study_.report.sensitivity.push_back(r);
      }
    }
  }

  std::optional<SensitivityRange> read_range(const ParameterInfo& info, const JsonField& v) const {
    if (!v.json().is_array() || v.json().size() != 2) {
      v.value_problem("must be [low, high], two numbers");
      return std::nullopt;
    }
    const std::vector<JsonField> ends = v.elements();
    const std::string note = " (the physical range of " + std::string(info.name) + ")";
    const auto low = ends[0].parameter_value(info, note);
    const auto high = ends[1].parameter_value(info, note);
    if (!low || !high) return std::nullopt;
    if (!(*low < *high)) {
      v.value_problem("low must be < high");
      return std::nullopt;
    }
    if (!held_fixed(info, v)) return std::nullopt;
    return SensitivityRange{&info, *low, *high};
  }

  // One-at-a-time changes need a parameter that has one value in every design: not swept, and
  // neither the source nor the target of a same_as link (changing one would break the link).
  bool held_fixed(const ParameterInfo& info, const JsonField& at) const {
    const ParameterAxis* axis = study_.axis(&info);
    std::string why;
    if (axis != nullptr && axis->values.size() > 1) why = "is swept by the study";
    if (axis != nullptr && axis->same_as != nullptr) why = "is linked by same_as";
    for (const ParameterAxis& a : study_.axes) {
      if (a.same_as == &info) why = "is the source of a same_as link";
    }
    if (why.empty()) return true;
    at.problem(std::string(info.name) + " " + why +
               "; sensitivity takes a parameter the study holds fixed");
    return false;
  }

  // --- "plots": true | false ---------------------------------------------------------------
  void read_plots(const JsonField& v) {
    if (const auto plots = v.boolean()) study_.report.plots = *plots;
  }

  // --- "html": true | false ----------------------------------------------------------------
  void read_html(const JsonField& v) {
    if (const auto html = v.boolean()) study_.report.html = *html;
  }

  const MetricInputs& given_;
  Study& study_;
};

}  // namespace

void read_report_section(const JsonField& report, const MetricInputs& given, Study& study) {
  ReportReader(given, study).read(report);
}

}  // namespace drivesweep
