#include "drivesweep/report/baseline_report.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/json_values.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {
namespace {

// "1st", "2nd", "3rd", "4th", "11th", "98th".
std::string ordinal(std::uint64_t n) {
  const std::uint64_t tens = n % 100 / 10, ones = n % 10;
  const char* suffix = tens == 1   ? "th"
                       : ones == 1 ? "st"
                       : ones == 2 ? "nd"
                       : ones == 3 ? "rd"
                                   : "th";
  return std::to_string(n) + suffix;
}

std::string source_text(const Baseline& b) {
  return b.source.empty() ? std::string("the study's parameters") : b.source;
}

// Where a feasible baseline ranks, `ahead` feasible designs before it.
std::string rank_text(const SweepResult& result, const BaselineStanding& s, std::uint64_t ahead) {
  const std::uint64_t n = result.counts.feasible;
  const std::string of =
      std::to_string(n) + " feasible designs" + (result.interrupted ? " evaluated" : "");
  if (s.grid_index) return "ranks " + ordinal(ahead + 1) + " of the " + of;
  const std::string would = "not a design of the grid; it would rank " + ordinal(ahead + 1);
  if (ahead == 0) return would + ", before all " + of;
  if (ahead == n) return would + ", after all " + of;
  return would + ", between #" + std::to_string(ahead) + " and #" + std::to_string(ahead + 1) +
         " of the " + of;
}

// The values #1 and the baseline are compared by: the objective metric's, or an uncertain
// study's statistic across the scenarios (the baseline's only when it meets every limit there;
// else none, NaN), which is what the designs are ranked by.
struct ComparedValues {
  double best = 0, base = 0;
  std::string what;  // "time_to_distance_s", "worst time_to_distance_s across 25 scenarios"
};

ComparedValues compared_values(const Study& study, const SweepResult& result) {
  const Metric m = study.objective->metric;
  const Candidate& best = result.candidates.front();
  if (study.uncertainty && best.robust) {
    const Evaluation& e = result.baseline->evaluation;
    return {best.robust->statistic,
            e.verdict == Verdict::feasible ? e.objective : std::numeric_limits<double>::quiet_NaN(),
            ranked_by(study)};
  }
  return {best.metrics[m], result.baseline->evaluation.metrics[m], std::string(to_string(m))};
}

// The sentence on #1 against the baseline: "#1 is 0.08541 s (7.766 %) better in
// time_to_distance_s: 1.0144 against 1.0998".
std::string gain_text(const Study& study, const SweepResult& result) {
  const Metric m = study.objective->metric;
  const ComparedValues v = compared_values(study, result);
  const auto gain = objective_gain(study, result);
  if (!gain) {
    return "#1's " + v.what + " is " + format_cell(v.best, 5) + ", the baseline's " +
           format_cell(v.base, 5) + ": no gain can be computed";
  }
  const std::string unit = info(m).unit.empty() ? "" : " " + std::string(info(m).unit);
  std::string text = "#1 is " + format_significant(std::fabs(gain->absolute), 4) + unit;
  if (gain->percent) text += " (" + format_significant(std::fabs(*gain->percent), 4) + " %)";
  text += gain->absolute > 0 ? " better" : gain->absolute < 0 ? " worse" : " no better";
  return text + " in " + (study.uncertainty ? "the " : "") + v.what +
         " than the baseline: " + format_significant(v.best, 5) + " against " +
         format_significant(v.base, 5);
}

// #1 and the baseline, one row each, in the ranked table's columns.
TextTable comparison_table(const Study& study, const SweepResult& result) {
  TextTable t = ranked_columns(study, "design");
  if (!result.candidates.empty()) {
    const Candidate& best = result.candidates.front();
    t.rows.push_back(ranked_row(study, "#1", best.design, best.metrics, best.grid_index));
  }
  t.rows.push_back(
      ranked_row(study, "baseline", study.baseline->design, result.baseline->evaluation.metrics));
  return t;
}

std::string closing_text(const Study& study, const SweepResult& result) {
  if (result.candidates.empty()) return "No feasible design to compare it with.";
  if (!study.objective) return "";
  return gain_text(study, result) + ".";
}

}  // namespace

std::optional<ObjectiveGain> objective_gain(const Study& study, const SweepResult& result) {
  if (!result.baseline || result.candidates.empty() || !study.objective) return std::nullopt;
  const ComparedValues v = compared_values(study, result);
  const double best = v.best, base = v.base;
  if (!std::isfinite(best) || !std::isfinite(base)) return std::nullopt;
  ObjectiveGain g;
  g.absolute = study.objective->maximize ? best - base : base - best;
  if (base != 0.0) g.percent = 100.0 * g.absolute / std::fabs(base);
  return g;
}

std::string baseline_standing_text(const Study& study, const SweepResult& result) {
  const BaselineStanding& s = *result.baseline;
  const Evaluation& e = s.evaluation;
  if (e.verdict == Verdict::unreachable) {
    return "infeasible: it does not reach the objective within the simulated " +
           format_value(study.simulation.total_time_s) + " s (unreachable); no rank";
  }
  if (e.verdict != Verdict::feasible) {
    return "infeasible: it fails " + rejection_name(study, e.rejection()) +
           " (the first constraint it fails, in the order of the counts); no rank";
  }
  if (!s.ahead) return "feasible; no exact rank (the search does not evaluate every design)";
  return "feasible; " + rank_text(result, s, *s.ahead);
}

std::string baseline_console(const Study& study, const SweepResult& result) {
  if (!result.baseline || !study.baseline) return "";
  return "\nBaseline (" + source_text(*study.baseline) +
         "): " + baseline_standing_text(study, result) + "\n" +
         comparison_table(study, result).to_console() + closing_text(study, result) + "\n";
}

std::string baseline_markdown(const Study& study, const SweepResult& result) {
  if (!result.baseline || !study.baseline) return "";
  return "## Baseline\n\nThe baseline (" + source_text(*study.baseline) +
         ", the study's current design) is " + baseline_standing_text(study, result) + ".\n\n" +
         comparison_table(study, result).to_markdown() + "\n" + closing_text(study, result) +
         " Its every parameter and metric are in results.json (\"baseline\").\n";
}

nlohmann::ordered_json baseline_json(const Study& study, const SweepResult& result) {
  const BaselineStanding& s = *result.baseline;
  nlohmann::ordered_json j;
  j["source"] = study.baseline->source.empty() ? "parameters" : study.baseline->source;
  j["grid_index"] = s.grid_index ? nlohmann::ordered_json(*s.grid_index) : nullptr;
  j["feasible"] = s.feasible();
  j["rejected_by"] = s.feasible()
                         ? nlohmann::ordered_json(nullptr)
                         : nlohmann::ordered_json(rejection_name(study, s.evaluation.rejection()));
  j["rank"] = s.ahead ? nlohmann::ordered_json(*s.ahead + 1) : nullptr;
  j["parameters"] = parameters_json(study.baseline->design, result_parameters(study));
  j["metrics"] = metrics_json(s.evaluation.metrics, result_metrics(study));
  const auto gain = objective_gain(study, result);
  j["objective_gain"] =
      gain ? nlohmann::ordered_json{{"absolute", gain->absolute},
                                    {"percent", gain->percent
                                                    ? nlohmann::ordered_json(*gain->percent)
                                                    : nlohmann::ordered_json(nullptr)}}
           : nlohmann::ordered_json(nullptr);
  return j;
}

}  // namespace drivesweep
