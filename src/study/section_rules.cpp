#include "study/section_rules.hpp"

#include <cstddef>
#include <string>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {
namespace {

// Without scenarios there is one value per design and a limit holds or not.
void check_no_scenario_keys(const Study& study, const JsonPlace& root) {
  if (study.objective && study.objective->statistic) {
    root.child("objective")
        .child("statistic")
        .value_problem("\"" + to_string(*study.objective->statistic) + "\"",
                       "a statistic needs an \"uncertainty\" block: without scenarios there is "
                       "one value per design");
  }
  const JsonPlace limits = root.child("constraints").child("limits");
  for (std::size_t i = 0; i < study.constraints.limits.size(); ++i) {
    if (study.constraints.limits[i].probability) {
      limits.child(i)
          .child("probability")
          .value_problem(format_value(*study.constraints.limits[i].probability),
                         "a probability needs an \"uncertainty\" block: without scenarios a limit "
                         "holds or not");
    }
  }
}

// The Pareto axes of an uncertain study take the objective's statistic (AxisStatistics); a
// yes/no metric has a worst value and percentiles, but its mean is no yes or no.
void check_pareto_statistic(const Study& study, const JsonPlace& root) {
  if (!study.objective || study.objective->statistic->kind != RobustStatistic::Kind::mean) {
    return;
  }
  const JsonPlace pareto = root.child("report").child("pareto");
  for (std::size_t i = 0; i < study.report.pareto.size(); ++i) {
    const ParetoMetric& m = study.report.pareto[i];
    if (!info(m.metric).is_boolean) continue;
    pareto.child(i)
        .child(m.maximize ? "maximize" : "minimize")
        .value_problem("\"" + std::string(to_string(m.metric)) + "\"",
                       "a yes/no metric has no mean across the scenarios, and a Pareto axis "
                       "takes the objective's statistic (\"mean\"): rank by \"worst\" or a "
                       "percentile, or take the metric out of /report/pareto");
  }
}

}  // namespace

void check_search_takes_parts(const Study& study, const StudyGivens& givens) {
  if (study.search != SearchMethod::nlopt) return;
  const JsonPlace at = givens.root.place().child("search").child("method");
  for (const ParameterAxis& a : study.axes) {
    if (a.is_part_axis() && a.values.size() > 1) {
      at.value_problem("\"nlopt\"", "the NLopt search cannot vary the part axis /parameters/" +
                                        a.part_kind + "; use \"grid\"");
      return;
    }
  }
  if (study.constraints.weight) {
    at.value_problem("\"nlopt\"",
                     "the NLopt search does not apply /constraints/weight; use \"grid\"");
  }
}

void check_metric_needs(const Study& study, const MetricInputs& inputs, const StudyGivens& givens) {
  const JsonPlace root = givens.root.place();
  const JsonPlace limits = root.child("constraints").child("limits");
  for (std::size_t i = 0; i < study.constraints.limits.size(); ++i) {
    const std::string need = unmet_need(study.constraints.limits[i].metric, inputs);
    if (!need.empty()) limits.child(i).problem(need);
  }
  // An objective's distance is checked where it was read, with the objective's own keys.
  if (study.objective && study.objective->metric != Metric::time_to_distance_s) {
    const std::string need = unmet_need(study.objective->metric, inputs);
    if (!need.empty()) root.child("objective").problem(need);
  }
  if (study.objective && study.objective->then) {
    const std::string need = unmet_need(study.objective->then->metric, inputs);
    if (!need.empty()) root.child("objective").child("then").problem(need);
  }
}

void check_scenario_keys(const Study& study, const StudyGivens& givens) {
  // A refused "uncertainty" block is reported already: its study is taken as uncertain.
  if (!study.uncertainty && !givens.root.member("uncertainty")) {
    check_no_scenario_keys(study, givens.root.place());
  } else {
    check_pareto_statistic(study, givens.root.place());
  }
}

}  // namespace drivesweep
