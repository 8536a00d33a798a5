#include "drivesweep/report/motion_plots.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/trajectory.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/report/plot_values.hpp"
#include "drivesweep/report/result_columns.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// Points per exact trajectory (the Euler method keeps the study's own time step).
constexpr double kExactSamples = 300;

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
    out.t.push_back(plot_number(row.time_s));
    out.speed_mph.push_back(plot_number(units::mph_from_m_per_s(row.speed_m_per_s)));
    out.distance_ft.push_back(plot_number(row.distance_m / units::kMetresPerFoot));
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
    if (at) s["mark"] = {{"x", plot_number(*time_s)}, {"y", plot_number(*at)}};
  }
  return s;
}

}  // namespace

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

}  // namespace drivesweep
