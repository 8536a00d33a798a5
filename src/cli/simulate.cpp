// `drivesweep simulate [FILE]`: the spec's one-design calculator.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/design_input.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/match.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/trajectory.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/model/validation.hpp"
#include "drivesweep/model/wheel_sync.hpp"
#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/report/calculator_csv.hpp"
#include "drivesweep/report/json_values.hpp"
#include "drivesweep/report/match_csv.hpp"
#include "drivesweep/report/text_table.hpp"
#include "drivesweep/study/match_inputs.hpp"

namespace drivesweep::cli {
namespace {

struct SimulateOptions {
  std::optional<std::string> file;
  std::vector<std::string> set;
  std::optional<std::string> method;
  std::optional<double> dt;
  std::optional<double> t_end;
  std::optional<double> distance_ft;
  std::optional<std::string> csv;
  bool csv_plain = false;
  std::optional<std::string> match_csv;
  bool json = false;
};

// The default distance of the time_to_distance_s headline: the spec author's 16 ft question.
constexpr double kDefaultDistanceFt = 16.0;

// Mismatches below this are round-off of a synced design (e.g. 1.7e-14 % on the spec's own).
constexpr double kSyncedMismatchPercent = 1e-9;

void apply_settings(const SimulateOptions& o, DesignInput& in) {
  Diagnostics diag;
  if (o.method) {
    if (auto m = parse_method(*o.method)) {
      in.settings.method = *m;
    } else {
      diag.add("--method " + *o.method + ": must be \"euler\" or \"exact\"");
    }
  }
  if (o.dt) in.settings.time_step_s = *o.dt;
  if (o.t_end) in.settings.total_time_s = *o.t_end;
  for (const RangeProblem& p : validate(in.settings)) {
    const std::string flag = p.field == "time_step_s" ? "--dt" : "--t-end";
    diag.add(in.source + ": " + p.field + " = " + format_value(p.value) + "; " + p.rule +
             (o.dt || o.t_end ? " (" + flag + ")" : ""));
  }
  if (o.distance_ft) {
    if (!(*o.distance_ft > 0.0) || !std::isfinite(*o.distance_ft)) {
      diag.add("--distance-ft " + format_value(*o.distance_ft) + ": must be a finite number > 0");
    } else {
      in.distance_m = *o.distance_ft * units::kMetresPerFoot;
    }
  }
  if (!in.distance_m) in.distance_m = kDefaultDistanceFt * units::kMetresPerFoot;
  diag.throw_if_any();
}

// Whether the design's printout and --json list the parameter: one its model uses, and an
// optional one only when given (an optional one with a default of its own, such as the ambient
// temperature, when it differs from it or the design computes the match model's metrics).
bool lists_parameter(const DesignInput& in, const ParameterInfo& p) {
  if (!uses(in.settings.model, p)) return false;
  const double value = in.design.*p.member;
  if (!p.is_optional) return true;
  if (value == 0.0 || value < 0.0) return false;
  const std::optional<double> fallback = default_value(p);
  return in.settings.match_model_metrics || !fallback || value != *fallback;
}

void print_design(const DesignInput& in) {
  std::cout << "Design: " << in.source << "\n";
  for (const ParameterInfo& p : parameter_table()) {
    const double value = in.design.*p.member;
    if (!lists_parameter(in, p)) continue;
    const std::size_t width = std::max<std::size_t>(30, p.name.size() + 1);
    std::cout << "  " << p.name << std::string(width - p.name.size(), ' ') << format_value(value)
              << "\n";
  }
  const SimulationSettings& s = in.settings;
  if (s.model == DriveModel::physical) {
    std::cout << "Model: physical (winding and pack resistance, phase and battery current "
                 "limits; docs/physical-model.md)\n";
  }
  std::cout << "Method: " << to_string(s.method)
            << (s.method == Method::euler ? " (the spec calculator's explicit Euler loop)"
                                          : " (closed-form solution, sampled at the time steps)")
            << ", dt " << format_value(s.time_step_s) << " s, " << format_value(s.total_time_s)
            << " s\n\n";
}

// One printed row of the time table: its numbers, column by column, and the status.
struct TimeRow {
  std::vector<double> values;
  bool traction_limited = false;
};

// A column's cells: a value below kRoundOffShare of the column's largest magnitude is the
// round-off of a zero (a force of 2.9e-14 N once top speed is reached) and prints as 0.
constexpr double kRoundOffShare = 1e-12;
std::vector<std::string> column_cells(const std::vector<TimeRow>& rows, std::size_t column,
                                      int digits) {
  double scale = 0;
  for (const TimeRow& r : rows) scale = std::max(scale, std::fabs(r.values[column]));
  std::vector<std::string> cells;
  for (const TimeRow& r : rows) {
    const double x = r.values[column];
    cells.push_back(std::fabs(x) <= kRoundOffShare * scale ? "0" : format_cell(x, digits));
  }
  return cells;
}

void print_time_table(const DesignInput& in) {
  // Like the calculator's console, one row per 0.1 s; --csv has every step.
  const double every_s = std::max(0.1, in.settings.time_step_s);
  const bool physical = in.settings.model == DriveModel::physical;
  TextTable t{{"time s", "speed mph", "distance ft", "accel g", "force N", "torque N m", "status"},
              {}};
  std::vector<int> digits{4, 5, 5, 4, 5, 5};
  if (physical) {
    t.headers.insert(t.headers.end(), {"phase A", "pack A", "pack V"});
    digits.insert(digits.end(), {5, 5, 5});
  }
  double next_print = 0.0;
  std::size_t steps = 0;
  std::vector<TimeRow> rows;
  for_each_row(in.design, in.settings, [&](const EulerRow& r) {
    ++steps;
    if (r.time_s + 1e-9 < next_print) return;
    next_print += every_s;
    TimeRow row{
        {r.time_s, units::mph_from_m_per_s(r.speed_m_per_s), r.distance_m / units::kMetresPerFoot,
         r.accel_m_per_s2 / units::kStandardGravity, r.force_n, r.torque_nm},
        r.traction_limited};
    if (physical) {
      row.values.insert(row.values.end(), {r.phase_current_a, r.pack_current_a, r.pack_voltage_v});
    }
    rows.push_back(std::move(row));
  });
  std::vector<std::vector<std::string>> columns;
  for (std::size_t c = 0; c < digits.size(); ++c)
    columns.push_back(column_cells(rows, c, digits[c]));
  // The status follows the motion's columns, before the physical model's currents.
  const auto status_at = std::ranges::find(t.headers, "status") - t.headers.begin();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> cells;
    for (const std::vector<std::string>& column : columns) cells.push_back(column[i]);
    cells.insert(cells.begin() + status_at, rows[i].traction_limited ? "LIMIT" : "MOTOR");
    t.rows.push_back(std::move(cells));
  }
  std::cout << t.to_console() << "(" << t.rows.size() << " of " << steps
            << " rows shown; --csv OUT writes every step)\n\n";
}

// The match model's metrics the design computes and has the inputs of.
std::vector<Metric> match_model_metrics_shown(const DesignInput& in) {
  std::vector<Metric> out;
  if (!in.settings.match_model_metrics) return out;
  const MatchModelInputs given = match_model_inputs(in.design, in.settings);
  for (std::size_t i = kFirstMatchModelMetric; i < kMetricCount; ++i) {
    const auto m = static_cast<Metric>(i);
    if (unmet_match_model_need(m, given).empty()) out.push_back(m);
  }
  return out;
}

std::string headline_value(Metric m, double x) {
  if (m == Metric::time_to_distance_s && !std::isfinite(x)) return "not reached";
  if (std::isinf(x) &&
      (m == Metric::push_time_to_winding_limit_s || m == Metric::match_winding_limit_time_s)) {
    return "never";
  }
  if (std::isinf(x) && m == Metric::pivot_180_time_s) return "not finished";
  if (info(m).is_boolean) return x != 0.0 ? "yes" : "no";
  return format_cell(x, 6);
}

void print_headlines(const DesignInput& in, bool mismatched) {
  const Metrics front = compute_metrics(in.design, in.settings, in.distance_m, Axle::front);
  const std::string distance =
      format_significant(*in.distance_m / units::kMetresPerFoot, 6) + " ft";
  std::vector<Metric> shown{Metric::time_to_distance_s,
                            Metric::top_speed_mph,
                            Metric::speed_at_end_mph,
                            Metric::pushing_force_robot_n,
                            Metric::max_accel_g,
                            Metric::traction_ratio,
                            Metric::traction_limited_at_stall,
                            Metric::traction_limited_time_s,
                            Metric::traction_current_limit_a,
                            Metric::stall_torque_nm,
                            Metric::traction_limit_torque_nm};
  if (in.design.has_cog()) {
    shown.push_back(Metric::front_normal_load_n);
    shown.push_back(Metric::rear_normal_load_n);
  }
  if (in.settings.model == DriveModel::physical) {
    for (std::size_t i = kSpecMetricCount; i < kFirstBeltMetric; ++i) {
      const auto m = static_cast<Metric>(i);
      if (m != Metric::sprint_temperature_rise_k || in.design.has_heat_capacity()) {
        shown.push_back(m);
      }
    }
  }
  const std::vector<Metric> match_model = match_model_metrics_shown(in);
  shown.insert(shown.end(), match_model.begin(), match_model.end());
  TextTable t{{"metric", mismatched ? "with K front" : "value"}, {}};
  std::optional<Metrics> rear;
  if (mismatched) {
    rear = compute_metrics(in.design, in.settings, in.distance_m, Axle::rear);
    t.headers.push_back("with K rear");
  }
  for (Metric m : shown) {
    std::string name(to_string(m));
    if (m == Metric::time_to_distance_s) name += " (" + distance + ")";
    std::vector<std::string> row{name, headline_value(m, front[m])};
    if (rear) row.push_back(headline_value(m, (*rear)[m]));
    t.rows.push_back(std::move(row));
  }
  std::cout << "Results (per side unless \"robot\"):\n" << t.to_console();
  if (!std::isfinite(front[Metric::time_to_distance_s])) {
    std::cout << "The robot does not cover " << distance << " within "
              << format_value(in.settings.total_time_s) << " s.\n";
  }
}

// Says plainly when the axles would fight, and what would sync them (eq. 23).
bool report_mismatch(const DesignInput& in) {
  const DriveConstants c = derive_constants(in.design);
  const double pct = wheel_speed_mismatch_percent(c);
  if (!(pct > kSyncedMismatchPercent)) return false;
  const double teeth = rear_pulley_teeth_for_sync(in.design);
  const double nearest_teeth = std::max(1.0, std::round(teeth));
  Design with_teeth = in.design;
  with_teeth.rear_pulley_teeth = nearest_teeth;
  const double wheel_in = rear_wheel_diameter_for_sync_in(in.design);
  std::cout << "WARNING: the front and rear wheels do not roll at the same speed (eq. 23).\n"
            << "  K_sys front " << format_significant(c.k_sys_front_m_per_rad, 8) << " m/rad, rear "
            << format_significant(c.k_sys_rear_m_per_rad, 8) << " m/rad: mismatch "
            << format_cell(pct, 4) << " %.\n"
            << "  The axles will fight each other; the two result columns below, computed with\n"
            << "  each axle's K_sys, bound what such a drivetrain does.\n";
  if (std::isfinite(teeth) && std::isfinite(wheel_in)) {
    std::cout << "  To sync it: rear_pulley_teeth " << format_value(nearest_teeth) << " (exact "
              << format_significant(teeth, 6) << ", leaves "
              << format_cell(wheel_speed_mismatch_percent(derive_constants(with_teeth)), 3)
              << " %), or rear_wheel_diameter_in " << format_significant(wheel_in, 6)
              << " (mind the ride height).\n";
  } else {
    std::cout << "  No finite rear pulley tooth count or rear wheel diameter syncs it.\n";
  }
  std::cout << "\n";
  return true;
}

// Runs the design's match, writing its time series (every time step of match time, and each
// segment's ends) to `path`.
MatchOutcome write_match_series(const DesignInput& in, const std::string& path) {
  std::vector<MatchSample> samples;
  const MatchOutcome outcome = run_match(in.design, in.settings, *in.settings.match, &samples);
  AtomicFile file(path);
  write_match_csv(file.stream(), samples);
  file.commit();
  return outcome;
}

// Says when the match could not be run to its end, and why the series stops.
void print_match_end(const DesignInput& in, const MatchOutcome& outcome) {
  if (outcome.reachable) return;
  std::cout << "\nThe match is unreachable: a sprint or turn of its cycle is not finished within "
            << format_value(in.settings.total_time_s)
            << " s (total_time_s), or the robot cannot pivot; the match CSV stops there.\n";
}

int run_simulate(const SimulateOptions& o) {
  DesignInput in = load_design_input(o.file);
  apply_overrides(in, o.set);
  apply_settings(o, in);
  print_warnings(in.warnings);
  if (o.match_csv && !in.settings.match) {
    throw InputError("--match-csv " + *o.match_csv + ": " + in.source +
                     " has no \"match\" block (a physical design's {\"duration_s\", "
                     "\"cycle\"}) to run");
  }
  if (o.csv) {
    AtomicFile file(*o.csv);
    write_calculator_csv(file.stream(), in.design, in.settings,
                         o.csv_plain ? CsvLayout::plain : CsvLayout::calculator);
    file.commit();
  }
  std::optional<MatchOutcome> match;
  if (o.match_csv) match = write_match_series(in, *o.match_csv);
  if (o.json) {
    const Metrics m = compute_metrics(in.design, in.settings, in.distance_m);
    const DriveModel model = in.settings.model;
    std::vector<const ParameterInfo*> params;
    for (const ParameterInfo& p : parameter_table()) {
      if (lists_parameter(in, p)) params.push_back(&p);
    }
    std::vector<Metric> metrics;
    for (const MetricInfo& mi : metric_table()) {
      if (!computes(model, mi.metric)) continue;
      const bool load =
          mi.metric == Metric::front_normal_load_n || mi.metric == Metric::rear_normal_load_n;
      if (load && !in.design.has_cog()) continue;
      if (mi.metric == Metric::sprint_temperature_rise_k && !in.design.has_heat_capacity()) {
        continue;
      }
      if (is_match_model_metric(mi.metric)) continue;  // listed below, when computed
      metrics.push_back(mi.metric);
    }
    const std::vector<Metric> match_model = match_model_metrics_shown(in);
    metrics.insert(metrics.end(), match_model.begin(), match_model.end());
    nlohmann::ordered_json j;
    j["parameters"] = parameters_json(in.design, params);
    j["metrics"] = metrics_json(m, metrics);
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  print_design(in);
  print_time_table(in);
  const bool mismatched = report_mismatch(in);
  print_headlines(in, mismatched);
  if (match) print_match_end(in, *match);
  if (o.csv) std::cout << "\nWrote " << *o.csv << "\n";
  if (o.match_csv) std::cout << (o.csv ? "" : "\n") << "Wrote " << *o.match_csv << "\n";
  return kExitOk;
}

}  // namespace

void setup_simulate(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate one design, as the spec's calculator");
  sub->add_option("file", opts->file,
                  "Design JSON or DrivetrainInputTemplate.txt (default: the spec's Table 5)");
  sub->add_option("--set", opts->set, "Override a parameter: NAME=VALUE (repeatable)");
  sub->add_option("--method", opts->method,
                  "exact or euler (default: the design file's, exact when it names none, as in "
                  "a study; euler for the built-in design and a DrivetrainInputTemplate.txt)");
  sub->add_option("--dt", opts->dt, "Time step in s");
  sub->add_option("--t-end", opts->t_end, "Simulated time in s");
  sub->add_option("--distance-ft", opts->distance_ft, "Distance for time_to_distance_s (16)");
  CLI::Option* csv =
      sub->add_option("--csv", opts->csv, "Write the calculator's CSV, one row per step");
  sub->add_flag("--csv-plain", opts->csv_plain,
                "With --csv: one header row (time_s,speed_mph,...) and the rows only, no "
                "configuration block")
      ->needs(csv);
  sub->add_option("--match-csv", opts->match_csv,
                  "Write the design's match as CSV: segment, time, winding and case "
                  "temperature, pack current and charge (the design needs a \"match\")");
  sub->add_flag("--json", opts->json, "Print {\"parameters\", \"metrics\"} as JSON");
  sub->callback([opts, &exit_code] { exit_code = run_simulate(*opts); });
}

}  // namespace drivesweep::cli
