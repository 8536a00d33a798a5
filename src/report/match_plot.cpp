#include "drivesweep/report/match_plot.hpp"

#include <cmath>
#include <string>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/match_report.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// Plot data needs no more than 6 significant digits; null where unknown.
ordered_json number(double x) {
  if (!std::isfinite(x)) return ordered_json();
  return std::stod(format_significant(x, 6));
}

std::string run_label(const MatchRun& r) {
  if (!r.outcome.reachable) return r.label + ": match unreachable";
  return r.label + ": peak " + format_significant(r.outcome.peak_winding_c, 4) + " C";
}

ordered_json series_of(const MatchRun& r) {
  ordered_json t = ordered_json::array(), winding = ordered_json::array(),
               case_c = ordered_json::array();
  for (const MatchSample& s : r.trace) {
    t.push_back(number(s.t_s));
    winding.push_back(number(s.winding_c));
    case_c.push_back(number(s.case_c));
  }
  ordered_json s{{"label", run_label(r)},
                 {"x", std::move(t)},
                 {"winding", std::move(winding)},
                 {"case", std::move(case_c)}};
  if (r.chosen) s["highlight"] = true;
  if (r.baseline) s["baseline"] = true;
  return s;
}

}  // namespace

void add_match_temperature_plot(const Study& study, const SweepResult& result, PlotPlan& plan) {
  if (!study.simulation.match) return;
  if (result.candidates.empty()) {
    plan.skipped.push_back("Temperatures over the match: no feasible design.");
    return;
  }
  const std::vector<MatchRun> runs =
      run_study_match(study, result, kMatchPlotDesigns, kMatchPlotSamples);
  ordered_json series = ordered_json::array();
  for (const MatchRun& r : runs) series.push_back(series_of(r));
  ordered_json plot{
      {"kind", "match"},
      {"file", kMatchPlotFile},
      {"title", "One motor's winding and case temperature over the " +
                    format_significant(study.simulation.match->duration_s, 6) + " s match"},
      {"x_label", "match time (s)"},
      {"y_label", "temperature (C)"},
      {"case_label", "dotted: the motor's case"},
      {"series", std::move(series)}};
  const Design& base = study.base;
  if (base.has_winding_limit()) {
    plot["limit"] = {
        {"y", base.motor_max_winding_temperature_c},
        {"label", "winding limit " + format_value(base.motor_max_winding_temperature_c) + " C"}};
  }
  plan.data["plots"].push_back(std::move(plot));
  std::string caption =
      "The winding (solid) and case (dotted) temperature of one motor of the top " +
      std::to_string(std::min(result.candidates.size(), kMatchPlotDesigns)) +
      " designs through the match, from the ambient; the rank-1 design is red";
  if (study.baseline && result.baseline) caption += ", the study's baseline black and dashed";
  if (base.has_winding_limit()) caption += "; the grey line is the windings' limit";
  plan.images.push_back({kMatchPlotFile, "Temperatures over the match", caption + "."});
}

}  // namespace drivesweep
