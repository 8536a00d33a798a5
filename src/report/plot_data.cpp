#include "drivesweep/report/plot_data.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/match_plot.hpp"
#include "drivesweep/report/motion_plots.hpp"
#include "drivesweep/report/pareto_archive.hpp"
#include "drivesweep/report/plot_labels.hpp"
#include "drivesweep/report/plot_values.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/review_files.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// --- the Pareto scatter ----------------------------------------------------------------------

// Whether Pareto metric `i` takes more than one value over the front and the sample.
bool varies(const ParetoFront& f, const std::vector<FeasibleSample::Entry>& sample, std::size_t i) {
  const Metric m = f.metrics[i].metric;
  const double first = tie_rounded(f.groups.front().metrics[m]);
  for (const ParetoGroup& g : f.groups) {
    if (tie_rounded(g.metrics[m]) != first) return true;
  }
  for (const FeasibleSample::Entry& e : sample) {
    if (tie_rounded(e.metrics[m]) != first) return true;
  }
  return false;
}

std::string direction(const ParetoMetric& m) {
  return m.maximize ? "higher is better" : "lower is better";
}

ordered_json series(const std::vector<const Metrics*>& points, Metric mx, Metric my) {
  ordered_json x = ordered_json::array(), y = ordered_json::array();
  for (const Metrics* m : points) {
    x.push_back(plot_number((*m)[mx]));
    y.push_back(plot_number((*m)[my]));
  }
  return {{"x", std::move(x)}, {"y", std::move(y)}};
}

void add_pareto_plot(const Study& study, const SweepResult& result, const DesignReview& review,
                     PlotPlan& plan) {
  const ParetoFront& f = *review.pareto;
  std::vector<std::size_t> axes, constant;
  for (std::size_t i = 0; i < f.metrics.size(); ++i) {
    (axes.size() < 2 && varies(f, review.sample, i) ? axes : constant).push_back(i);
  }
  if (axes.size() < 2) {
    plan.skipped.push_back(
        "Pareto scatter: fewer than two Pareto metrics vary over the feasible designs.");
    return;
  }
  const Metric mx = f.metrics[axes[0]].metric, my = f.metrics[axes[1]].metric;
  // An uncertain study's values are its statistics across the scenarios: labelled so.
  const std::optional<RobustStatistic> statistic =
      study.uncertainty ? study.objective->statistic : std::nullopt;
  auto stat_label = [&](Metric m, bool unit) {
    return statistic_label(statistic, axis_label(m, study, unit));
  };
  std::vector<const Metrics*> front, sample;
  for (const ParetoGroup& g : f.groups) front.push_back(&g.metrics);
  for (const FeasibleSample::Entry& e : review.sample) sample.push_back(&e.metrics);
  const std::string sampled = sample.size() < result.counts.feasible
                                  ? "a sample of " + std::to_string(sample.size()) + " of the " +
                                        std::to_string(result.counts.feasible) + " feasible designs"
                                  : "all " + std::to_string(sample.size()) + " feasible designs";
  ordered_json sets = ordered_json::array();
  ordered_json s = series(sample, mx, my);
  s["label"] = sampled;
  s["style"] = "feasible";
  sets.push_back(std::move(s));
  ordered_json fr = series(front, mx, my);
  fr["label"] = "Pareto front, " + std::to_string(f.groups.size()) +
                (f.groups.size() == 1 ? " group" : " groups");
  fr["style"] = "front";
  sets.push_back(std::move(fr));
  ordered_json points = ordered_json::array();
  auto point = [&](const Metrics& m, const std::string& label, const char* style) {
    points.push_back(
        {{"x", plot_number(m[mx])}, {"y", plot_number(m[my])}, {"label", label}, {"style", style}});
  };
  if (!review.ranked_values.empty())
    point(review.ranked_values.front(), "#1, the chosen design", "chosen");
  point(f.groups[f.knee].metrics, "knee point", "knee");
  // The baseline's nominal values; an uncertain study's front is over statistics it has not.
  const auto baseline = study.uncertainty ? std::nullopt : baseline_view(study, result);
  if (baseline) point(*baseline->metrics, baseline_name(result), "baseline");
  plan.data["plots"].push_back(
      {{"kind", "scatter"},
       {"file", kParetoPlotFile},
       {"title", "Pareto front on " + stat_label(mx, false) + " and " + stat_label(my, false)},
       {"x_label", stat_label(mx, true) + ", " + direction(f.metrics[axes[0]])},
       {"y_label", stat_label(my, true) + ", " + direction(f.metrics[axes[1]])},
       {"sets", std::move(sets)},
       {"points", std::move(points)}});
  std::string caption =
      "The Pareto front (designs with identical metrics are one point) "
      "among " +
      sampled + " (grey), on " + std::string(to_string(mx)) + " and " + std::string(to_string(my)) +
      ", the first two Pareto metrics that vary; star: the rank-1 design; "
      "diamond: the knee point" +
      std::string(baseline ? "; cross: the study's baseline." : ".");
  if (study.uncertainty) {
    caption += " Each value is the design's " + to_string(*statistic) + " across the " +
               format_value(study.uncertainty->scenario_count()) + " scenarios (the nominal " +
               "values are in " + kParetoCsvFile + ").";
  }
  for (std::size_t i : constant) {
    const Metric m = f.metrics[i].metric;
    caption += varies(f, review.sample, i)
                   ? " The front is over " + std::string(to_string(m)) +
                         " too, so some front points may look dominated here."
                   : " " + std::string(to_string(m)) + " is left out: it is " +
                         with_unit(m, study, table_cell(m, f.groups.front().metrics[m])) +
                         " for every feasible design plotted.";
  }
  plan.images.push_back({kParetoPlotFile, "Pareto front", caption});
}

// The Pareto scatter, or why there is none.
void add_pareto_plot_if_any(const Study& study, const SweepResult& result,
                            const DesignReview& review, PlotPlan& plan) {
  if (!review.pareto) {
    plan.skipped.push_back("Pareto scatter: the study lists no Pareto metrics (report.pareto).");
  } else if (review.pareto->groups.empty()) {
    plan.skipped.push_back("Pareto scatter: no feasible design.");
  } else {
    add_pareto_plot(study, result, review, plan);
  }
}

// --- the heat map ----------------------------------------------------------------------------

void add_heat_map(const Study& study, const SweepResult& result, const HeatMap& h, PlotPlan& plan) {
  const std::size_t nx = h.x_values.size();
  ordered_json z = ordered_json::array();
  for (std::size_t iy = 0; iy < h.y_values.size(); ++iy) {
    ordered_json row = ordered_json::array();
    for (std::size_t ix = 0; ix < nx; ++ix) row.push_back(plot_number(h.best[iy * nx + ix]));
    z.push_back(std::move(row));
  }
  const Objective& o = *study.objective;
  ordered_json plot{{"kind", "heatmap"},
                    {"file", kHeatMapPlotFile},
                    {"title", "Best " + axis_label(o.metric, study, false) + " by " +
                                  axis_label(*h.x, false) + " and " + axis_label(*h.y, false)},
                    {"x_label", axis_label(*h.x)},
                    {"y_label", axis_label(*h.y)},
                    {"z_label", "best " + axis_label(o.metric, study) + ", " +
                                    (o.maximize ? "higher is better" : "lower is better")},
                    {"better", o.maximize ? "higher" : "lower"},
                    {"x", h.x_values},
                    {"y", h.y_values},
                    {"z", std::move(z)}};
  if (!result.candidates.empty()) {
    const Design& d = result.candidates.front().design;
    plot["mark"] = {{"x", d.*h.x->member}, {"y", d.*h.y->member}, {"label", "#1"}};
  }
  // The baseline where it falls on the map's grid of values.
  const bool baseline_on_map =
      study.baseline && result.baseline &&
      std::ranges::binary_search(h.x_values, study.baseline->design.*h.x->member) &&
      std::ranges::binary_search(h.y_values, study.baseline->design.*h.y->member);
  if (baseline_on_map) {
    const Design& b = study.baseline->design;
    plot["baseline"] = {
        {"x", b.*h.x->member}, {"y", b.*h.y->member}, {"label", baseline_name(result)}};
  }
  plan.data["plots"].push_back(std::move(plot));
  plan.images.push_back({kHeatMapPlotFile, "Heat map of the objective",
                         "Each cell is the best " + std::string(to_string(o.metric)) +
                             " of the feasible designs with that " + std::string(h.x->name) +
                             " and " + std::string(h.y->name) +
                             " (any values of the other parameters); grey cells "
                             "have no feasible design; the star is the rank-1 design" +
                             (baseline_on_map ? ", the cross the study's baseline" : "") +
                             ". The axes are " + h.why + ": " + std::string(h.x->name) +
                             " moves the best objective by " +
                             with_unit(o.metric, study, format_significant(h.x_spread, 4)) + ", " +
                             std::string(h.y->name) + " by " +
                             with_unit(o.metric, study, format_significant(h.y_spread, 4)) + "."});
}

// --- the spread across the scenarios ---------------------------------------------------------

// One box per top design: its objective's p10 to p90 across the scenarios, whiskers from min to
// max, the mean and the statistic it is ranked by marked (RobustSpread).
void add_robust_spread_plot(const Study& study, const SweepResult& result, PlotPlan& plan) {
  if (result.candidates.empty()) {
    plan.skipped.push_back("Spread across the scenarios: no feasible design.");
    return;
  }
  const std::size_t shown = std::min(result.candidates.size(), kMaxBoxedDesigns);
  const std::string stat = to_string(*study.objective->statistic);
  ordered_json boxes = ordered_json::array();
  std::vector<std::size_t> open;  // ranks with a value not reached in some scenario
  for (std::size_t k = 0; k < shown; ++k) {
    const Candidate& c = result.candidates[k];
    const RobustSpread& r = *c.robust;
    if (!std::isfinite(r.min) || !std::isfinite(r.max)) open.push_back(c.rank);
    boxes.push_back({{"label", "#" + std::to_string(c.rank)},
                     {"highlight", c.rank == 1},
                     {"min", plot_number(r.min)},
                     {"p10", plot_number(r.p10)},
                     {"mean", plot_number(r.mean)},
                     {"p90", plot_number(r.p90)},
                     {"max", plot_number(r.max)},
                     {"statistic", plot_number(r.statistic)}});
  }
  const Metric m = study.objective->metric;
  const std::size_t n = result.candidates.size();
  const std::string ranked = n == 1 ? "ranked design" : std::to_string(n) + " ranked designs";
  const std::string which =
      shown == n ? "the " + ranked : "the top " + std::to_string(shown) + " of the " + ranked;
  plan.data["plots"].push_back(
      {{"kind", "box"},
       {"file", kRobustSpreadPlotFile},
       {"title", axis_label(m, study, false) + " across " +
                     format_value(study.uncertainty->scenario_count()) + " scenarios, " + which +
                     "\nbox: p10 to p90, whiskers: min to max, dot: mean, diamond: " + stat},
       {"x_label", "rank (by the " + stat + ")"},
       {"y_label", axis_label(m, study) + ", " +
                       (study.objective->maximize ? "higher is better" : "lower is better")},
       {"statistic_label", stat + " (ranked by)"},
       {"boxes", std::move(boxes)}});
  std::string caption = "One box per design of " + which +
                        ", left to right by rank: " + std::string(to_string(m)) +
                        " in each scenario (ranked by the " + ranked_by(study) +
                        "). The box spans p10 to p90 (nearest rank), the whiskers min to max; the "
                        "dot is the mean and the diamond the " +
                        stat + " the designs are ranked by; the rank-1 design is red.";
  if (!open.empty()) {
    caption += " " + rank_list(open) +
               ": a whisker is cut at the box, the objective not being reached in some scenario.";
  }
  plan.images.push_back({kRobustSpreadPlotFile, "Spread across the scenarios", caption});
}

}  // namespace

PlotPlan plan_plots(const Study& study, const SweepResult& result, const DesignReview& review) {
  PlotPlan plan;
  plan.data["study"] = study.name;
  plan.data["plots"] = ordered_json::array();
  if (study.uncertainty) {
    add_robust_spread_plot(study, result, plan);
    plan.skipped.push_back(
        "Speed, distance and heat-map plots: an uncertain study draws its spread across the "
        "scenarios and its Pareto front over the statistics only (they would show the nominal "
        "values alone).");
    add_pareto_plot_if_any(study, result, review, plan);
    return plan;
  }
  add_motion_plots(study, result, plan);
  add_match_temperature_plot(study, result, plan);
  add_pareto_plot_if_any(study, result, review, plan);
  if (review.heat_map && study.objective) {
    add_heat_map(study, result, *review.heat_map, plan);
  } else {
    plan.skipped.push_back(
        "Heat map: it needs two swept parameters with a feasible design between them.");
  }
  return plan;
}

}  // namespace drivesweep
