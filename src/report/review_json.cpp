#include "drivesweep/report/review_json.hpp"

#include <algorithm>
#include <cmath>

#include "drivesweep/report/json_values.hpp"
#include "drivesweep/report/result_columns.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

ordered_json number(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(); }

ordered_json pareto_json(const Study& study, const ParetoFront& f) {
  const auto params = result_parameters(study);
  const auto metrics = result_metrics(study);
  ordered_json listed = ordered_json::array();
  for (const ParetoMetric& m : f.metrics) {
    listed.push_back({{m.maximize ? "maximize" : "minimize", std::string(to_string(m.metric))}});
  }
  std::vector<Metric> axes;
  for (const ParetoMetric& m : f.metrics) axes.push_back(m.metric);
  ordered_json front = ordered_json::array();
  for (std::size_t i = 0; i < f.groups.size(); ++i) {
    const ParetoGroup& g = f.groups[i];
    // An uncertain study's group: the nominal metrics, and the statistics the front is over.
    const bool robust = !f.nominal.empty();
    ordered_json group{{"rank", i + 1},
                       {"grid_index", g.grid_index},
                       {"designs", g.count},
                       {"knee", i == f.knee},
                       {"parameters", parameters_json(g.design, params)},
                       {"metrics", metrics_json(robust ? f.nominal[i] : g.metrics, metrics)}};
    if (robust) group["across_scenarios"] = metrics_json(g.metrics, axes);
    front.push_back(std::move(group));
  }
  return {{"metrics", std::move(listed)},
          {"groups", f.groups.size()},
          {"designs", f.designs},
          {"complete", f.dropped_groups == 0},
          {"cap", f.cap},
          {"dropped_groups", f.dropped_groups},
          {"knee_point", knee_point_definition()},
          {"front", std::move(front)}};
}

// The metrics each sensitivity case lists: the objective, the Pareto metrics and the metrics
// of the limits, each once.
std::vector<Metric> sensitivity_metrics(const Study& study) {
  std::vector<Metric> out;
  auto add = [&](Metric m) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  };
  add(study.objective->metric);
  for (const ParetoMetric& m : study.report.pareto) add(m.metric);
  for (const MetricLimit& l : study.constraints.limits) add(l.metric);
  return out;
}

ordered_json case_json(const SensitivityCase& c, const std::vector<Metric>& metrics) {
  const bool ok = c.verdict == Verdict::feasible;
  return {{"parameter", std::string(c.parameter->name)},
          {"value", c.value},
          {"objective", number(c.objective)},
          {"rank", c.rank},
          {"meets_constraints", ok},
          {"fails", ok ? ordered_json() : ordered_json(std::string(to_string(c.verdict)))},
          {"metrics", metrics_json(c.metrics, metrics)}};
}

ordered_json sensitivity_json(const Study& study, const SensitivityTable& t) {
  const auto metrics = sensitivity_metrics(study);
  ordered_json ranges = ordered_json::array();
  for (const SensitivityRange& r : t.ranges) {
    ranges.push_back({{"name", std::string(r.parameter->name)},
                      {"nominal", study.base.*r.parameter->member},
                      {"low", r.low},
                      {"high", r.high}});
  }
  ordered_json designs = ordered_json::array();
  for (const SensitivityRow& row : t.rows) {
    ordered_json cases = ordered_json::array();
    for (const SensitivityCase& c : row.cases) cases.push_back(case_json(c, metrics));
    const bool nominal = row.worst_objective_case == row.cases.size();
    const SensitivityCase* w = nominal ? nullptr : &row.cases[row.worst_objective_case];
    designs.push_back(
        {{"rank", row.rank},
         {"grid_index", row.grid_index},
         {"objective", number(row.objective)},
         {"cases", std::move(cases)},
         {"worst_case",
          {{"objective", number(row.worst_objective)},
           {"parameter", w ? ordered_json(std::string(w->parameter->name)) : ordered_json()},
           {"value", w ? ordered_json(w->value) : ordered_json()},
           {"rank", row.worst_rank}}}});
  }
  return {{"objective", std::string(to_string(study.objective->metric))},
          {"method",
           "one parameter at a time at its low and high value; rank among the ranked designs "
           "at that value, those meeting every constraint first, ties by nominal rank; worst "
           "case over the nominal and every value tried"},
          {"parameters", std::move(ranges)},
          {"designs", std::move(designs)}};
}

}  // namespace

void add_review_json(const Study& study, const DesignReview& review, ordered_json& j) {
  if (review.pareto) j["pareto"] = pareto_json(study, *review.pareto);
  if (review.sensitivity) j["sensitivity"] = sensitivity_json(study, *review.sensitivity);
}

}  // namespace drivesweep
