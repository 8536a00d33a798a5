#include "drivesweep/report/plot_data.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/trajectory.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/report/match_plot.hpp"
#include "drivesweep/report/pareto_archive.hpp"
#include "drivesweep/report/plot_labels.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/review_files.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// Points per exact trajectory (the Euler method keeps the study's own time step).
constexpr double kExactSamples = 300;

// Plot data needs no more than 6 significant digits; null where unknown or unreached.
ordered_json number(double x) {
  if (!std::isfinite(x)) return ordered_json();
  return std::stod(format_significant(x, 6));
}

// The baseline's design and metrics, when the study names one and its metrics were computed
// (a baseline that fails a geometric constraint has none).
struct BaselineView {
  const Design* design = nullptr;
  const Metrics* metrics = nullptr;
};
std::optional<BaselineView> baseline_view(const Study& study, const SweepResult& result) {
  if (!study.baseline || !result.baseline) return std::nullopt;
  const Evaluation& e = result.baseline->evaluation;
  if (is_geometric_rejection(e.verdict)) return std::nullopt;
  return BaselineView{&study.baseline->design, &e.metrics};
}

// "the baseline (rank 12)", "the baseline (fails traction_ratio >= 1)".
std::string baseline_name(const SweepResult& result) {
  const BaselineStanding& b = *result.baseline;
  if (b.feasible() && b.ahead) return "baseline (rank " + std::to_string(*b.ahead + 1) + ")";
  if (b.feasible()) return "baseline";
  return "baseline (infeasible: " + std::string(to_string(b.evaluation.verdict)) + ")";
}

// --- speed and distance against time -------------------------------------------------------

// Designs with equal motion constants (to the ranking's round-off) move identically: the spec
// model's five (the rest 0), or the physical curve's.
using MotionKey = std::array<double, 13>;
MotionKey motion_key(const Design& d, DriveModel model) {
  if (model == DriveModel::physical) {
    const PhysicalConstants c = physical_constants(d, Axle::front);
    return {tie_rounded(c.k_sys_m_per_rad),          tie_rounded(c.torque_constant_nm_per_a),
            tie_rounded(c.torque_per_amp_nm),        tie_rounded(c.motors_on_pack),
            tie_rounded(c.open_circuit_v),           tie_rounded(c.motor_resistance_ohm),
            tie_rounded(c.battery_resistance_ohm),   tie_rounded(c.phase_limit_a),
            tie_rounded(c.battery_limit_a),          tie_rounded(c.no_load_current_a),
            tie_rounded(c.traction_limit_torque_nm), tie_rounded(c.rolling_torque_nm),
            tie_rounded(c.inertia_eq_kg_m2)};
  }
  const MotionConstants c = motion_constants(d, derive_constants(d), Axle::front);
  return {tie_rounded(c.k_sys_m_per_rad), tie_rounded(c.stall_torque_nm),
          tie_rounded(c.no_load_speed_rad_s), tie_rounded(c.traction_limit_torque_nm),
          tie_rounded(c.inertia_eq_kg_m2)};
}

struct MotionGroup {
  std::vector<std::size_t> ranks;
  const Candidate* first = nullptr;
};

std::vector<MotionGroup> motion_groups(const std::vector<Candidate>& candidates, DriveModel model) {
  std::vector<MotionGroup> groups;
  std::vector<MotionKey> keys;
  for (const Candidate& c : candidates) {
    const auto key = motion_key(c.design, model);
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it != keys.end()) {
      groups[static_cast<std::size_t>(it - keys.begin())].ranks.push_back(c.rank);
    } else if (groups.size() < kMaxPlottedMotions) {
      keys.push_back(key);
      groups.push_back(MotionGroup{{c.rank}, &c});
    }
  }
  return groups;
}

// "#1-#3", "#1, #4", "#2".
std::string rank_list(const std::vector<std::size_t>& ranks) {
  std::string s;
  for (std::size_t i = 0; i < ranks.size();) {
    std::size_t j = i;
    while (j + 1 < ranks.size() && ranks[j + 1] == ranks[j] + 1) ++j;
    if (!s.empty()) s += ", ";
    s += "#" + std::to_string(ranks[i]);
    if (j > i) s += (j == i + 1 ? ", #" : "-#") + std::to_string(ranks[j]);
    i = j + 1;
  }
  return s;
}

std::string motion_summary(const Study& study, const Metrics& m) {
  std::string s;
  if (study.distance_m && std::isfinite(m[Metric::time_to_distance_s])) {
    s += format_significant(m[Metric::time_to_distance_s], 5) + " s to " +
         format_significant(*study.distance_m / units::kMetresPerFoot, 4) + " ft, ";
  }
  return s + "top " + format_significant(m[Metric::top_speed_mph], 3) + " mph";
}

std::string motion_label(const Study& study, const MotionGroup& g) {
  return rank_list(g.ranks) + ": " + motion_summary(study, g.first->metrics);
}

// "the 20 ranked designs", "the ranked design", "the best 8 motions of the 20 ranked designs".
std::string plotted_designs(const std::vector<MotionGroup>& groups, std::size_t ranked) {
  std::size_t covered = 0;
  for (const MotionGroup& g : groups) covered += g.ranks.size();
  const std::string designs =
      ranked == 1 ? "the ranked design" : "the " + std::to_string(ranked) + " ranked designs";
  if (covered < ranked) {
    return "the best " + std::to_string(groups.size()) + " motions of " + designs;
  }
  if (groups.size() == ranked) return designs;
  return designs + (groups.size() == 1 ? " (one motion)"
                                       : " (" + std::to_string(groups.size()) + " motions)");
}

// The speed of a sampled line at time t, linearly between its samples (t inside the samples).
std::optional<double> value_at(const ordered_json& xs, const ordered_json& ys, double t) {
  for (std::size_t i = 1; i < xs.size(); ++i) {
    if (xs[i].is_null() || ys[i].is_null() || xs[i - 1].is_null() || ys[i - 1].is_null()) continue;
    const double x0 = xs[i - 1].get<double>(), x1 = xs[i].get<double>();
    if (t < x0 || t > x1) continue;
    const double y0 = ys[i - 1].get<double>(), y1 = ys[i].get<double>();
    return x1 > x0 ? y0 + (y1 - y0) * (t - x0) / (x1 - x0) : y1;
  }
  return std::nullopt;
}

// The slowest plotted time to the study's distance; 0 when there is no distance or a plotted
// design does not reach it.
double slowest_time_s(const Study& study, const std::vector<MotionGroup>& groups) {
  double slowest = 0;
  for (const MotionGroup& g : groups) {
    const double t = g.first->metrics[Metric::time_to_distance_s];
    if (!study.distance_m || !std::isfinite(t)) return 0;
    slowest = std::max(slowest, t);
  }
  return slowest;
}

// The speed plot runs to twice the slowest time to the distance, rounded up to half a second
// (the curves are near top speed by then); the distance plot to 1.3 times it, rounded up to a
// tenth, so that the differences where the lines cross the distance stay visible. The whole
// simulated time when there is no distance to scale by.
double speed_window_s(const Study& study, double slowest_s) {
  if (slowest_s <= 0) return study.simulation.total_time_s;
  return std::min(study.simulation.total_time_s, std::ceil(4.0 * slowest_s) / 2.0);
}
double distance_window_s(const Study& study, double slowest_s) {
  if (slowest_s <= 0) return study.simulation.total_time_s;
  return std::min(study.simulation.total_time_s, std::ceil(13.0 * slowest_s) / 10.0);
}

struct Trajectory {
  ordered_json t = ordered_json::array();
  ordered_json speed_mph = ordered_json::array();
  ordered_json distance_ft = ordered_json::array();
};

Trajectory trajectory(const Study& study, const Design& d, double t_end_s) {
  SimulationSettings s = study.simulation;
  s.total_time_s = t_end_s;
  if (s.method == Method::exact) s.time_step_s = t_end_s / kExactSamples;
  Trajectory out;
  for_each_row(d, s, [&](const EulerRow& row) {
    out.t.push_back(number(row.time_s));
    out.speed_mph.push_back(number(units::mph_from_m_per_s(row.speed_m_per_s)));
    out.distance_ft.push_back(number(row.distance_m / units::kMetresPerFoot));
  });
  return out;
}

// One line of the speed or distance plot, with a dot where it reaches the objective's
// distance (`time_s`; none when not reached or not asked for).
ordered_json motion_series(const std::string& label, const Trajectory& t, bool speed,
                           std::optional<double> time_s, std::optional<double> distance_ft) {
  const ordered_json& y = speed ? t.speed_mph : t.distance_ft;
  ordered_json s{{"label", label}, {"x", t.t}, {"y", y}};
  if (time_s && std::isfinite(*time_s)) {
    const auto at = speed ? value_at(t.t, y, *time_s) : distance_ft;
    if (at) s["mark"] = {{"x", number(*time_s)}, {"y", number(*at)}};
  }
  return s;
}

void add_motion_plots(const Study& study, const SweepResult& result, PlotPlan& plan) {
  if (result.candidates.empty()) {
    plan.skipped.push_back("Speed and distance against time: no feasible design.");
    return;
  }
  const std::vector<MotionGroup> groups = motion_groups(result.candidates, study.simulation.model);
  const double slowest = slowest_time_s(study, groups);
  const std::optional<double> distance_ft =
      study.distance_m ? std::optional(*study.distance_m / units::kMetresPerFoot) : std::nullopt;
  // The dots where each line reaches the objective's distance, when every plotted line does.
  auto reached = [&](const Metrics& m) {
    return slowest > 0 ? std::optional(m[Metric::time_to_distance_s]) : std::nullopt;
  };
  const double speed_end = speed_window_s(study, slowest);
  const double distance_end = distance_window_s(study, slowest);
  ordered_json speed = ordered_json::array(), distance = ordered_json::array();
  for (const MotionGroup& g : groups) {
    const std::string label = motion_label(study, g);
    const bool chosen = g.first->rank == 1;
    const auto time = reached(g.first->metrics);
    speed.push_back(motion_series(label, trajectory(study, g.first->design, speed_end), true, time,
                                  distance_ft));
    distance.push_back(motion_series(label, trajectory(study, g.first->design, distance_end), false,
                                     time, distance_ft));
    speed.back()["highlight"] = chosen;
    distance.back()["highlight"] = chosen;
  }
  const auto baseline = baseline_view(study, result);
  if (baseline) {
    const std::string label =
        baseline_name(result) + ": " + motion_summary(study, *baseline->metrics);
    const auto time = reached(*baseline->metrics);
    speed.push_back(motion_series(label, trajectory(study, *baseline->design, speed_end), true,
                                  time, distance_ft));
    distance.push_back(motion_series(label, trajectory(study, *baseline->design, distance_end),
                                     false, time, distance_ft));
    speed.back()["baseline"] = true;
    distance.back()["baseline"] = true;
  }
  const std::string which = plotted_designs(groups, result.candidates.size());
  ordered_json sp{{"kind", "lines"},
                  {"file", kSpeedPlotFile},
                  {"title", "Speed against time: " + which},
                  {"x_label", "time (s)"},
                  {"y_label", "speed (mph)"},
                  {"series", std::move(speed)}};
  ordered_json di{{"kind", "lines"},
                  {"file", kDistancePlotFile},
                  {"title", "Distance against time: " + which},
                  {"x_label", "time (s)"},
                  {"y_label", "distance (ft)"},
                  {"series", std::move(distance)},
                  {"zoom", true}};
  if (distance_ft) {
    const std::string at = format_significant(*distance_ft, 4) + " ft";
    di["hline"] = {{"y", *distance_ft}, {"label", at + " (the objective)"}};
    if (slowest > 0) sp["mark_label"] = "dots: where each line has covered " + at;
  }
  plan.data["plots"].push_back(std::move(sp));
  plan.data["plots"].push_back(std::move(di));
  std::string how = " Each line is one motion of " + which +
                    " (designs that move identically share a line, labelled with their ranks); "
                    "the rank-1 design is drawn thickest";
  if (baseline) how += ", the study's baseline dashed";
  how += ". Computed with the study's method (" + std::string(to_string(study.simulation.method)) +
         ").";
  const std::string dots =
      slowest > 0 ? " The dots mark where each line has covered the objective's distance." : "";
  plan.images.push_back(
      {kSpeedPlotFile, "Speed against time", "Speed of the top designs from rest." + dots + how});
  plan.images.push_back({kDistancePlotFile, "Distance against time",
                         "Distance covered from rest, up to a little past the slowest line's "
                         "time to the objective's distance (the dashed line)." +
                             dots + how});
}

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
    x.push_back(number((*m)[mx]));
    y.push_back(number((*m)[my]));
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
        {{"x", number(m[mx])}, {"y", number(m[my])}, {"label", label}, {"style", style}});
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
    for (std::size_t ix = 0; ix < nx; ++ix) row.push_back(number(h.best[iy * nx + ix]));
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
                     {"min", number(r.min)},
                     {"p10", number(r.p10)},
                     {"mean", number(r.mean)},
                     {"p90", number(r.p90)},
                     {"max", number(r.max)},
                     {"statistic", number(r.statistic)}});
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
