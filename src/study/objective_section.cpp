#include "study/objective_section.hpp"

#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

// The tie-break: {"minimize": metric} or {"maximize": metric}, another metric than the
// objective's.
void read_then(const JsonField& v, Study& study) {
  if (!v.check_keys({"minimize", "maximize"})) return;
  const auto minimize = v.member("minimize");
  const auto maximize = v.member("maximize");
  if (minimize && maximize) {
    v.problem("give one of \"minimize\" or \"maximize\", not both (one tie-break)");
    return;
  }
  if (!minimize && !maximize) {
    // A misspelt key has its own line already.
    if (v.members().empty()) v.problem("needs \"minimize\" or \"maximize\" with a metric name");
    return;
  }
  const JsonField& name = minimize ? *minimize : *maximize;
  const auto m = name.metric();
  if (!m || !study.objective) return;
  if (*m == study.objective->metric) {
    name.value_problem("is the objective's own metric: it breaks no tie on it");
    return;
  }
  study.objective->then = ThenObjective{*m, maximize.has_value()};
}

void read_statistic(const JsonField& v, Study& study) {
  const auto text = v.string("must be \"worst\", \"mean\" or a percentile such as \"p90\"");
  if (!text) return;
  const auto statistic = parse_statistic(*text);
  if (!statistic) {
    v.value_problem("must be \"worst\", \"mean\" or a percentile such as \"p90\"");
  } else if (statistic->kind == RobustStatistic::Kind::percentile &&
             !(statistic->percentile > 0.0 && statistic->percentile <= 100.0)) {
    v.value_problem("a percentile must be in (0, 100]");
  } else if (study.objective) {
    study.objective->statistic = statistic;
  }
}

}  // namespace

void read_objective_section(const JsonField& v, Study& study) {
  if (!v.check_keys({"minimize", "maximize", "distance_ft", "distance_m", "statistic", "then"})) {
    return;
  }
  const auto minimize = v.member("minimize");
  const auto maximize = v.member("maximize");
  if (minimize && maximize) {
    v.problem("give one of \"minimize\" or \"maximize\", not both (one objective)");
  } else if (!minimize && !maximize) {
    v.problem("needs \"minimize\" or \"maximize\" with a metric name");
  } else if (const auto m = (minimize ? *minimize : *maximize).metric()) {
    study.objective = Objective{*m, maximize.has_value(), std::nullopt, std::nullopt};
  }
  if (const auto statistic = v.member("statistic")) read_statistic(*statistic, study);
  if (const auto then = v.member("then")) read_then(*then, study);
  const auto ft = v.member("distance_ft");
  const auto m = v.member("distance_m");
  if (ft && m) {
    v.problem("give \"distance_ft\" or \"distance_m\", not both");
  } else if (ft || m) {
    if (const auto d = (ft ? *ft : *m).positive()) {
      study.distance_m = ft ? *d * units::kMetresPerFoot : *d;
    }
  }
  if (study.objective && study.objective->metric == Metric::time_to_distance_s &&
      !study.distance_m && !(ft || m)) {
    v.problem("time_to_distance_s needs \"distance_ft\" or \"distance_m\"");
  }
}

}  // namespace drivesweep
