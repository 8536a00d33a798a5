#include "drivesweep/fit/fit_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "drivesweep/fit/sprint_prediction.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/plot_decimation.hpp"
#include "drivesweep/report/text_table.hpp"

namespace drivesweep {
namespace {

// The model's curve in a log's plot: this many points over the log's time.
constexpr std::size_t kCurvePoints = 400;

nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

std::string cell(double x) { return format_cell(x, 6); }

struct Entry {
  std::string name;
  double value, error;
};

std::vector<Entry> entries(const FitProblem& p, const FitOutcome& o) {
  std::vector<Entry> out;
  for (std::size_t i = 0; i < p.parameter_count(); ++i) {
    out.push_back({p.name(i), o.fit.x[i], o.stats.standard_error[i]});
  }
  return out;
}

std::string channel_label(const LogChannel& ch) { return ch.column; }

// A logged column in words with its unit, for a plot's y axis: "speed (mph)".
std::string plot_label(const LogChannel& ch, bool residual) {
  const bool si = ch.si_per_unit == 1.0;
  std::string words, unit;
  switch (ch.quantity) {
    case LoggedQuantity::speed:
      words = "speed", unit = si ? "m/s" : "mph";
      break;
    case LoggedQuantity::distance:
      words = "distance", unit = si ? "m" : "ft";
      break;
    case LoggedQuantity::motor_speed:
      words = "motor speed", unit = "erpm";
      break;
    case LoggedQuantity::battery_current:
      words = "pack current", unit = "A";
      break;
    case LoggedQuantity::battery_voltage:
      words = "pack voltage", unit = "V";
      break;
    case LoggedQuantity::phase_current:
      words = "phase current", unit = "A";
      break;
  }
  return words + (residual ? " residual" : "") + " (" + unit + ")";
}

// The lines that say whether the fit can be trusted and what fitted-design.json holds.
std::vector<std::string> trust_lines(const FitProblem& p, const FitOutcome& o) {
  std::vector<std::string> out;
  if (!o.trusted()) {
    std::string hits;
    for (const BoundHit& h : o.at_bounds) {
      hits += (hits.empty() ? "" : "; ") + describe_bound_hit(p, o.fit.x, h);
    }
    out.push_back("NOT TRUSTED: " + hits +
                  ". A value pressed against its bound is where the optimiser stopped, not what "
                  "the logs say: check the logs' units and the design file, or widen the bounds "
                  "(a {\"from\", \"to\"} interval in the design file)");
  }
  if (!o.writes_fitted_design()) {
    out.push_back(
        "fitted-design.json is not written: a fitted value is at its bound (--accept-bounds "
        "writes it all the same)");
  } else if (!o.trusted()) {
    out.push_back("fitted-design.json is written all the same (--accept-bounds)");
  }
  if (!o.not_identifiable.empty() && o.writes_fitted_design()) {
    std::string kept;
    for (std::size_t k = 0; k < o.not_identifiable.size(); ++k) {
      const std::size_t i = o.not_identifiable[k];
      kept += std::string(k == 0                               ? ""
                          : k + 1 == o.not_identifiable.size() ? " and "
                                                               : ", ") +
              p.name(i) + " " + format_value(p.base().*(p.free()[i].info->member));
    }
    const bool one = o.not_identifiable.size() == 1;
    const bool all = o.not_identifiable.size() == p.free().size();
    out.push_back("fitted-design.json keeps the design file's " + kept +
                  ": the logs cannot identify " + (one ? "it" : "them") +
                  " (the warnings say why); " + (all ? "the time offsets" : "the other values") +
                  " are fitted with " + (one ? "it" : "them") + " held there");
  }
  return out;
}

const char* bound_side(const FitOutcome& o, std::size_t i) {
  for (const BoundHit& h : o.at_bounds) {
    if (h.parameter == i) return h.upper ? "upper" : "lower";
  }
  return nullptr;
}

}  // namespace

bool FitOutcome::identifiable(std::size_t i) const noexcept {
  return std::find(not_identifiable.begin(), not_identifiable.end(), i) == not_identifiable.end();
}

std::vector<double> FitOutcome::written_x(const FitProblem& problem) const {
  std::vector<double> x = fit.x;
  for (const std::size_t i : not_identifiable) {
    x[i] = problem.base().*(problem.free()[i].info->member);
  }
  return x;
}

std::string log_plot_file(std::size_t i) { return "log-" + std::to_string(i + 1) + ".png"; }
std::string residual_plot_file(std::size_t i) {
  return "residuals-" + std::to_string(i + 1) + ".png";
}

nlohmann::ordered_json fit_json(const FitProblem& p, const FitOutcome& o) {
  nlohmann::ordered_json j;
  j["design"] = o.design_source;
  j["model"] = std::string(to_string(p.settings().model));
  j["method"] = std::string(to_string(p.settings().method));
  if (p.settings().method == Method::euler) j["time_step_s"] = p.settings().time_step_s;
  j["seed"] = o.settings.seed;
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < p.free().size(); ++i) {
    const FreeParameter& f = p.free()[i];
    const char* side = bound_side(o, i);
    params[std::string(f.info->name)] = {
        {"value", number(o.fit.x[i])},
        {"standard_error", number(o.stats.standard_error[i])},
        {"design_value", number(p.base().*(f.info->member))},
        {"lower", f.bounds.min},
        {"upper", f.bounds.max},
        {"at_bound", side != nullptr ? nlohmann::ordered_json(side) : nullptr},
        {"identifiable", o.identifiable(i)},
        {"in_fitted_design", o.identifiable(i) ? "fitted value" : "design value"}};
  }
  j["parameters"] = std::move(params);
  nlohmann::ordered_json offsets = nlohmann::ordered_json::array();
  for (std::size_t l = 0; l < p.logs().size(); ++l) {
    const std::size_t i = p.free().size() + l;
    offsets.push_back({{"log", p.logs()[l].path},
                       {"value", number(o.fit.x[i])},
                       {"standard_error", number(o.stats.standard_error[i])}});
  }
  j["time_offsets_s"] = std::move(offsets);
  nlohmann::ordered_json names = nlohmann::ordered_json::array();
  nlohmann::ordered_json matrix = nlohmann::ordered_json::array();
  for (std::size_t a = 0; a < p.parameter_count(); ++a) {
    names.push_back(p.name(a));
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (std::size_t b = 0; b < p.parameter_count(); ++b) {
      row.push_back(number(o.stats.correlation[a][b]));
    }
    matrix.push_back(std::move(row));
  }
  j["correlation"] = {{"names", std::move(names)}, {"matrix", std::move(matrix)}};
  nlohmann::ordered_json residuals = nlohmann::ordered_json::array();
  for (const ChannelFit& c : o.stats.channels) {
    residuals.push_back({{"log", p.logs()[c.log].path},
                         {"column", p.logs()[c.log].channels[c.channel].column},
                         {"samples", c.samples},
                         {"rmse", number(c.rmse)},
                         {"r_squared", number(c.r_squared)},
                         {"weight", number(c.weight)}});
  }
  j["residuals"] = std::move(residuals);
  nlohmann::ordered_json logs = nlohmann::ordered_json::array();
  for (const FitLog& log : p.logs()) {
    nlohmann::ordered_json columns = nlohmann::ordered_json::array();
    for (const LogChannel& ch : log.channels) columns.push_back(ch.column);
    logs.push_back({{"path", log.path},
                    {"rows", log.time_s.size()},
                    {"first_time_s", log.time_s.front()},
                    {"last_time_s", log.time_s.back()},
                    {"columns", std::move(columns)},
                    {"ignored_columns", log.ignored_columns},
                    {"skipped_cells", log.skipped_cells}});
  }
  j["logs"] = std::move(logs);
  j["optimizer"] = {{"algorithm", "LN_BOBYQA"},
                    {"starts", o.settings.starts},
                    {"best_start", o.fit.best_start},
                    {"evaluations", o.fit.evaluations},
                    {"termination", std::string(to_string(o.fit.termination))},
                    {"weighted_sum_of_squares", number(o.fit.objective)},
                    {"residual_variance", number(o.stats.residual_variance)}};
  j["held_refit"] = nullptr;
  if (o.held_refit) {
    nlohmann::ordered_json held = nlohmann::ordered_json::array();
    for (const std::size_t i : o.not_identifiable) held.push_back(p.name(i));
    j["held_refit"] = {
        {"held", std::move(held)},
        {"all_free_weighted_sum_of_squares", number(o.held_refit->all_free_sum_of_squares)},
        {"held_weighted_sum_of_squares", number(o.held_refit->held_sum_of_squares)}};
  }
  j["warnings"] = o.warnings;
  nlohmann::ordered_json hits = nlohmann::ordered_json::array();
  for (const BoundHit& h : o.at_bounds) hits.push_back(describe_bound_hit(p, o.fit.x, h));
  j["at_bounds"] = std::move(hits);
  j["trusted"] = o.trusted();
  j["fitted_design_written"] = o.writes_fitted_design();
  return j;
}

namespace {

TextTable values_table(const FitProblem& p, const FitOutcome& o) {
  TextTable t{{"parameter", "fitted", "std error", "design file"}, {}};
  for (const Entry& e : entries(p, o)) {
    const std::size_t i = t.rows.size();
    const bool held = i < p.free().size() && !o.identifiable(i);
    t.rows.push_back({e.name, cell(e.value), held ? "held" : cell(e.error),
                      i < p.free().size() ? cell(p.base().*(p.free()[i].info->member)) : ""});
  }
  return t;
}

TextTable residuals_table(const FitProblem& p, const FitOutcome& o) {
  TextTable t{{"log", "column", "samples", "RMSE", "r^2"}, {}};
  for (const ChannelFit& c : o.stats.channels) {
    t.rows.push_back({p.logs()[c.log].path, channel_label(p.logs()[c.log].channels[c.channel]),
                      std::to_string(c.samples), cell(c.rmse), format_cell(c.r_squared, 6)});
  }
  return t;
}

TextTable correlation_table(const FitProblem& p, const FitOutcome& o) {
  TextTable t{{""}, {}};
  for (std::size_t a = 0; a < p.parameter_count(); ++a) t.headers.push_back(std::to_string(a + 1));
  for (std::size_t a = 0; a < p.parameter_count(); ++a) {
    std::vector<std::string> row{std::to_string(a + 1) + " " + p.name(a)};
    for (std::size_t b = 0; b < p.parameter_count(); ++b) {
      row.push_back(format_cell(o.stats.correlation[a][b], 3));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string heading(const FitProblem& p, const FitOutcome& o) {
  std::ostringstream s;
  s << p.logs().size() << (p.logs().size() == 1 ? " log" : " logs") << ", " << p.residual_count()
    << " values, fitted to " << o.design_source << " (model " << to_string(p.settings().model)
    << ", method " << to_string(p.settings().method);
  if (p.settings().method == Method::euler) {
    s << ", dt " << format_value(p.settings().time_step_s) << " s";
  }
  s << "); LN_BOBYQA from " << o.settings.starts << " starts (seed " << o.settings.seed << "), ";
  if (o.held_refit) {
    const std::size_t n = o.not_identifiable.size();
    s << "refitted with " << n << (n == 1 ? " parameter" : " parameters") << " held, ";
  }
  s << o.fit.evaluations << " evaluations";
  return s.str();
}

}  // namespace

std::string fit_summary(const FitProblem& p, const FitOutcome& o) {
  std::ostringstream s;
  s << "Fit: " << heading(p, o) << "\n\n"
    << values_table(p, o).to_console() << "\nResiduals:\n"
    << residuals_table(p, o).to_console() << "\nCorrelations:\n"
    << correlation_table(p, o).to_console();
  for (const FitLog& log : p.logs()) {
    if (log.skipped_cells > 0) {
      s << log.path << ": " << log.skipped_cells
        << (log.skipped_cells == 1 ? " empty cell" : " empty cells") << " skipped\n";
    }
  }
  for (const std::string& w : o.warnings) s << "WARNING: " << w << "\n";
  for (const std::string& line : trust_lines(p, o)) s << line << "\n";
  return s.str();
}

std::string fit_markdown(const FitProblem& p, const FitOutcome& o,
                         const std::string& plots_problem) {
  std::ostringstream s;
  s << "# Fit\n\n"
    << heading(p, o) << ".\n\n## Fitted values\n\n"
    << values_table(p, o).to_markdown() << "\n## Residuals\n\n"
    << residuals_table(p, o).to_markdown() << "\n## Correlations\n\n"
    << correlation_table(p, o).to_markdown() << "\n";
  if (const std::vector<std::string> trust = trust_lines(p, o); !trust.empty()) {
    s << "## Trust\n\n";
    for (const std::string& line : trust) s << "- " << line << "\n";
    s << "\n";
  }
  if (!o.warnings.empty()) {
    s << "## Warnings\n\n";
    for (const std::string& w : o.warnings) s << "- " << w << "\n";
    s << "\n";
  }
  s << "## Logs against the fitted model\n\n";
  if (!plots_problem.empty()) s << "No plots: " << plots_problem << "\n";
  for (std::size_t l = 0; l < p.logs().size() && plots_problem.empty(); ++l) {
    s << "### " << p.logs()[l].path << "\n\n![the log and the fitted model](" << log_plot_file(l)
      << ")\n\n![residuals](" << residual_plot_file(l) << ")\n\n";
  }
  return s.str();
}

namespace {

// The points of (t, y) a plot shows: at most kMostPlotPoints, y's envelope (plot_indices).
std::pair<std::vector<double>, std::vector<double>> kept_for_plot(const std::vector<double>& t,
                                                                  const std::vector<double>& y) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (const std::size_t i : plot_indices(y)) {
    out.first.push_back(t[i]);
    out.second.push_back(y[i]);
  }
  return out;
}

}  // namespace

nlohmann::ordered_json fit_plot_data(const FitProblem& p, const FitOutcome& o) {
  // The written design's prediction: a held parameter at the design's value.
  const std::vector<double> x = o.written_x(p);
  std::vector<double> predicted;
  if (!p.predict(x, predicted)) {
    predicted.assign(p.samples().size(), std::numeric_limits<double>::quiet_NaN());
  }
  const Design d = p.design_at(x);
  double until = 0.0;
  for (std::size_t l = 0; l < p.logs().size(); ++l) {
    until = std::max(until, p.logs()[l].time_s.back() - x[p.free().size() + l]);
  }
  const SprintPrediction model(d, p.settings(), until);
  nlohmann::ordered_json plots = nlohmann::ordered_json::array();
  for (std::size_t l = 0; l < p.logs().size(); ++l) {
    const FitLog& log = p.logs()[l];
    const double offset = x[p.free().size() + l];
    nlohmann::ordered_json panels = nlohmann::ordered_json::array();
    nlohmann::ordered_json residual_panels = nlohmann::ordered_json::array();
    for (std::size_t c = 0; c < log.channels.size(); ++c) {
      const LogChannel& ch = log.channels[c];
      std::vector<double> t, y, ry, mt, my;
      for (std::size_t i = 0; i < p.samples().size(); ++i) {
        const FitSample& s = p.samples()[i];
        if (s.log != l || s.channel != c) continue;
        t.push_back(s.time_s);
        y.push_back(s.value);
        ry.push_back(s.value - predicted[i]);
      }
      const double t0 = log.time_s.front(), t1 = log.time_s.back();
      for (std::size_t k = 0; k < kCurvePoints; ++k) {
        const double tk =
            t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(kCurvePoints - 1);
        mt.push_back(tk);
        my.push_back(model.at(ch.quantity, tk - offset) / ch.si_per_unit);
      }
      const auto [pt, py] = kept_for_plot(t, y);
      const auto [rt, rpy] = kept_for_plot(t, ry);
      panels.push_back({{"y_label", plot_label(ch, false)},
                        {"points", {{"x", pt}, {"y", py}, {"label", "logged"}}},
                        {"line", {{"x", mt}, {"y", my}, {"label", "fitted model"}}}});
      residual_panels.push_back(
          {{"y_label", plot_label(ch, true)},
           {"points", {{"x", rt}, {"y", rpy}, {"label", "logged - fitted"}}}});
    }
    plots.push_back({{"kind", "fit"},
                     {"file", log_plot_file(l)},
                     {"title", log.path + ": logged and fitted"},
                     {"x_label", "time in the log, s"},
                     {"panels", std::move(panels)}});
    plots.push_back({{"kind", "fit"},
                     {"file", residual_plot_file(l)},
                     {"title", log.path + ": residuals"},
                     {"x_label", "time in the log, s"},
                     {"panels", std::move(residual_panels)}});
  }
  return {{"study", "fit"}, {"plots", std::move(plots)}};
}

}  // namespace drivesweep
