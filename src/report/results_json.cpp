#include "drivesweep/report/results_json.hpp"

#include <cstdio>

#include "drivesweep/report/baseline_report.hpp"
#include "drivesweep/report/json_values.hpp"
#include "drivesweep/report/part_columns.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/review_json.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// Each entry of /constraints/limits under its own name, in their order.
ordered_json by_limit_json(const Study& study, const Counts& c) {
  ordered_json out = ordered_json::array();
  for (std::size_t i = 0; i < c.by_limit.size(); ++i) {
    out.push_back(
        {{"limit", rejection_name(study, {Verdict::limits, i})}, {"rejected", c.by_limit[i]}});
  }
  return out;
}

ordered_json counts_json(const Study& study, const Counts& c) {
  ordered_json rejected = ordered_json::object();
  for (Verdict v : {Verdict::ride_height, Verdict::wheel_speed_match, Verdict::belt,
                    Verdict::weight, Verdict::limits, Verdict::unreachable}) {
    // A study without belts or a weight budget keeps the counts it had before they existed.
    if (v == Verdict::belt && !study.constraints.belts) continue;
    if (v == Verdict::weight && !study.constraints.weight) continue;
    rejected[std::string(to_string(v))] = c.rejected(v);
  }
  ordered_json j = {{"total", c.total},
                    {"evaluated", c.evaluated()},
                    {"feasible", c.feasible},
                    {"rejected", rejected},
                    {"rejected_by_limit", by_limit_json(study, c)}};
  const Rejection last = c.last_rejecting();
  if (c.feasible == 0 && last.verdict != Verdict::feasible) {
    j["last_designs_rejected_by"] = rejection_name(study, last);
  }
  return j;
}

// A ranked design's objective across the scenarios (null where a value is not finite), and its
// nominal rank (null when it has none).
ordered_json across_scenarios_json(const Candidate& c) {
  const RobustSpread& r = *c.robust;
  auto value = [](double x) -> ordered_json {
    const auto v = finite_or_none(x);
    return v ? ordered_json(*v) : ordered_json(nullptr);
  };
  return {{"statistic", value(r.statistic)},
          {"min", value(r.min)},
          {"mean", value(r.mean)},
          {"p10", value(r.p10)},
          {"p90", value(r.p90)},
          {"max", value(r.max)},
          {"share_meeting_limits", r.share_meeting},
          {"nominal_rank", c.nominal_rank ? ordered_json(*c.nominal_rank) : ordered_json(nullptr)}};
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

ordered_json results_json_object(const Study& study, const SweepResult& result,
                                 const DesignReview& review) {
  const auto params = result_parameters(study);
  const auto metrics = result_metrics(study);
  ordered_json j;
  j["study"] = study.name;
  j["tool"] = "drivesweep";
  j["version"] = DRIVESWEEP_VERSION;
  j["study_hash"] = hex(study.hash);
  j["interrupted"] = result.interrupted;
  // The study's tie-break, as it names it (a study without one keeps the keys it had).
  if (study.objective && study.objective->then) {
    const ThenObjective& then = *study.objective->then;
    j["then"] = {{then.maximize ? "maximize" : "minimize", to_string(then.metric)}};
  }
  if (study.uncertainty && study.objective) {
    j["uncertainty"] = {
        {"scenarios", static_cast<std::uint64_t>(study.uncertainty->scenario_count())},
        {"statistic", to_string(*study.objective->statistic)},
        {"ranked_by", ranked_by(study)}};
  }
  j["counts"] = counts_json(study, result.counts);
  const PartColumns parts(study);
  const auto kinds = parts.kinds(false);
  ordered_json candidates = ordered_json::array();
  for (const Candidate& c : result.candidates) {
    ordered_json candidate = {{"rank", c.rank}, {"grid_index", c.grid_index}};
    // A study with parts names the part of each kind; one without keeps the keys it had.
    if (!kinds.empty()) {
      ordered_json chosen = ordered_json::object();
      const auto names = parts.names_at(kinds, c.grid_index);
      for (std::size_t i = 0; i < kinds.size(); ++i) {
        chosen[parts.axis(kinds[i]).part_kind] = names[i];
      }
      candidate["parts"] = std::move(chosen);
    }
    candidate["parameters"] = parameters_json(c.design, params);
    candidate["metrics"] = metrics_json(c.metrics, metrics);
    if (c.robust) candidate["across_scenarios"] = across_scenarios_json(c);
    candidates.push_back(std::move(candidate));
  }
  j["candidates"] = std::move(candidates);
  if (result.baseline && study.baseline) j["baseline"] = baseline_json(study, result);
  add_review_json(study, review, j);  // "pareto" and "sensitivity", when the study asks
  return j;
}

std::string results_json(const Study& study, const SweepResult& result,
                         const DesignReview& review) {
  return results_json_object(study, result, review).dump(2) + "\n";
}

}  // namespace drivesweep
