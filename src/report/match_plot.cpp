#include "drivesweep/report/match_plot.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/match_report.hpp"
#include "drivesweep/report/plot_values.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// "#1, #2: peak 39.86 C": the designs that share a line, and its peak.
std::string line_label(const std::string& who, const MatchOutcome& o) {
  if (!o.reachable) return who + ": match unreachable";
  return who + ": peak " + format_significant(o.peak_winding_c, 4) + " C";
}

// A run's temperatures as drawn (at plot precision), without its label.
ordered_json series_of(const MatchRun& r) {
  ordered_json t = ordered_json::array(), winding = ordered_json::array(),
               case_c = ordered_json::array();
  for (const MatchSample& s : r.trace) {
    t.push_back(plot_number(s.t_s));
    winding.push_back(plot_number(s.winding_c));
    case_c.push_back(plot_number(s.case_c));
  }
  return {{"x", std::move(t)}, {"winding", std::move(winding)}, {"case", std::move(case_c)}};
}

// One line of the plot: the ranked designs whose temperatures it draws (they differ only in
// what the match does not read, such as the rear axle), or the baseline.
struct MatchLine {
  const MatchRun* run;
  ordered_json series;
  std::vector<std::size_t> ranks;
};

// The ranked designs' runs in rank order, those that draw the same line merged; then the
// baseline's, on a line of its own.
std::vector<MatchLine> lines_of(const std::vector<MatchRun>& runs) {
  std::vector<MatchLine> lines;
  for (const MatchRun& r : runs) {
    ordered_json s = series_of(r);
    const auto same = std::ranges::find_if(lines, [&](const MatchLine& l) {
      return !r.baseline && !l.run->baseline && l.run->outcome.reachable == r.outcome.reachable &&
             l.series == s;
    });
    if (same != lines.end()) {
      same->ranks.push_back(r.rank);
    } else {
      lines.push_back({&r, std::move(s),
                       r.baseline ? std::vector<std::size_t>{} : std::vector<std::size_t>{r.rank}});
    }
  }
  return lines;
}

ordered_json line_json(const MatchLine& l) {
  const std::string who = l.run->baseline ? l.run->label : rank_list(l.ranks);
  ordered_json s{{"label", line_label(who, l.run->outcome)}};
  s.update(l.series);
  if (l.run->chosen) s["highlight"] = true;
  if (l.run->baseline) s["baseline"] = true;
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
  for (const MatchLine& l : lines_of(runs)) series.push_back(line_json(l));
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
      " designs through the match, from the ambient (designs whose temperatures coincide share a "
      "line, labelled with their ranks); the rank-1 design is red";
  if (study.baseline && result.baseline) caption += ", the study's baseline black and dashed";
  if (base.has_winding_limit()) caption += "; the grey line is the windings' limit";
  plan.images.push_back({kMatchPlotFile, "Temperatures over the match", caption + "."});
}

}  // namespace drivesweep
