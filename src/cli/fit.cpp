// `drivesweep fit LOG.csv ... --design DESIGN.json`: the unmeasured parameters of a design
// (mu, s, eta; the physical model's resistances) fitted to logged sprints.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/design_input.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress_bar.hpp"
#include "drivesweep/fit/fit_log.hpp"
#include "drivesweep/fit/fit_problem.hpp"
#include "drivesweep/fit/fit_report.hpp"
#include "drivesweep/fit/held_refit.hpp"
#include "drivesweep/fit/least_squares.hpp"
#include "drivesweep/io/design_writer.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/name_hint.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/io/template_reader.hpp"
#include "drivesweep/io/text_file.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/report/output_set.hpp"
#include "drivesweep/report/progress_line.hpp"
#include "drivesweep/report/review_files.hpp"

namespace drivesweep::cli {
namespace {

struct FitOptions {
  std::vector<std::string> logs;
  std::string design;
  std::vector<std::string> free;
  std::string out = "fit";
  std::optional<double> pole_pairs;
  std::optional<double> until_s;
  unsigned long seed = 1;
  bool no_plots = false;
  bool accept_bounds = false;
};

const std::vector<std::string> kSpecDefaultFree{"friction_coefficient", "speed_factor",
                                                "drivetrain_efficiency"};
const std::vector<std::string> kPhysicalDefaultFree{"friction_coefficient", "drivetrain_efficiency",
                                                    "motor_resistance_ohm",
                                                    "battery_resistance_ohm"};

// Parameters the sprint's motion and currents do not depend on, or that are counted, not
// measured: never fitted.
std::string not_fittable_reason(const ParameterInfo& p) {
  if (p.is_integer) return "is a whole number (a count, not fitted)";
  if (p.name == "cog_from_rear_contact_in" || p.name == "cog_to_front_contact_in" ||
      p.name == "motor_heat_capacity_j_per_k") {
    return "does not change the sprint's motion or currents";
  }
  return {};
}

std::vector<std::string> every_parameter_name() {
  std::vector<std::string> out;
  for (const ParameterInfo& p : parameter_table()) out.emplace_back(p.name);
  return out;
}

std::vector<std::string> free_names(const FitOptions& o, DriveModel model) {
  if (!o.free.empty()) return o.free;
  return model == DriveModel::physical ? kPhysicalDefaultFree : kSpecDefaultFree;
}

std::vector<FreeParameter> free_parameters(const std::vector<std::string>& names,
                                           const DesignInput& in) {
  Diagnostics diag;
  std::vector<FreeParameter> out;
  for (const std::string& n : names) {
    const ParameterInfo* p = find_parameter(n);
    if (p == nullptr) {
      diag.add("--free " + n + ": unknown parameter" + unknown_name_hint(n, NameKind::parameter));
      continue;
    }
    if (std::string why = not_fittable_reason(*p); !why.empty()) {
      diag.add("--free " + n + ": cannot be fitted: it " + why);
      continue;
    }
    if (std::string why = model_rule_violation(in.settings.model, *p); !why.empty()) {
      diag.add("--free " + n + ": " + why);
      continue;
    }
    if (std::any_of(out.begin(), out.end(), [&](const FreeParameter& f) { return f.info == p; })) {
      diag.add("--free " + n + ": named twice");
      continue;
    }
    FreeParameter f{p, p->hard};
    for (const auto& [info, range] : in.intervals) {
      if (info == p) f.bounds = range;
    }
    out.push_back(f);
  }
  for (const auto& [info, range] : in.intervals) {
    if (std::none_of(out.begin(), out.end(),
                     [&](const FreeParameter& f) { return f.info == info; })) {
      diag.add(in.source + ": /parameters/" + std::string(info->name) + " = " +
               format_value(range.min) + " to " + format_value(range.max) +
               "; only a --free parameter may be an interval (its bounds): give one value");
    }
  }
  diag.throw_if_any();
  return out;
}

// The spec model has no currents: such columns are left out, named in fit.json.
void drop_currents(FitLog& log) {
  std::erase_if(log.channels, [&](const LogChannel& ch) {
    const bool current = ch.quantity == LoggedQuantity::battery_current ||
                         ch.quantity == LoggedQuantity::battery_voltage ||
                         ch.quantity == LoggedQuantity::phase_current;
    if (current) log.ignored_columns.push_back(ch.column);
    return current;
  });
}

std::vector<FitLog> read_logs(const FitOptions& o, DriveModel model, std::size_t free_count) {
  Diagnostics diag;
  std::vector<FitLog> logs;
  for (const std::string& path : o.logs) {
    try {
      FitLog log = read_fit_log(path, LogReadOptions{o.pole_pairs});
      if (model == DriveModel::spec) drop_currents(log);
      std::size_t samples = 0;
      for (std::size_t i = 0; i < log.time_s.size(); ++i) {
        if (o.until_s && log.time_s[i] > *o.until_s) break;
        if (!std::isnan(log.motion().values[i])) ++samples;
      }
      if (samples < free_count + 2) {
        diag.add(path + ": " + std::to_string(samples) + " samples of " + log.motion().column +
                 (o.until_s ? " up to --until " + format_value(*o.until_s) : std::string()) +
                 "; too short to fit: " + std::to_string(free_count) +
                 " free parameters need at least " + std::to_string(free_count + 2));
        continue;
      }
      logs.push_back(std::move(log));
    } catch (const InputError& e) {
      for (const std::string& p : e.problems()) diag.add(p);
    }
  }
  diag.throw_if_any();
  return logs;
}

void check_options(const FitOptions& o) {
  Diagnostics diag;
  if (o.pole_pairs && (*o.pole_pairs != std::floor(*o.pole_pairs))) {
    diag.add("--pole-pairs " + format_value(*o.pole_pairs) + ": must be a whole number");
  }
  diag.throw_if_any();
}

// The design file with the fitted values: a study file keeps everything else it says (its
// objective, constraints and output: a study to run as it is, or to sweep from); the
// calculator's template becomes a design file as `import` writes it.
// A parameter the logs cannot identify keeps the design's value (an interval's midpoint), the
// others fitted with it held there.
std::string fitted_design(const FitProblem& problem, const FitOutcome& outcome,
                          const DesignInput& in, const FitOptions& o) {
  const Design fitted = problem.design_at(outcome.written_x(problem));
  if (is_template_file(o.design)) {
    return design_json(in.name + "-fitted", fitted, in.settings);
  }
  auto j = nlohmann::ordered_json::parse(read_text_file(o.design));
  j["name"] = in.name + "-fitted";
  std::string fitted_names, kept_names;
  for (std::size_t i = 0; i < problem.free().size(); ++i) {
    const std::string name(problem.free()[i].info->name);
    std::string& names = outcome.identifiable(i) ? fitted_names : kept_names;
    names += (names.empty() ? "" : ", ") + name;
    j["parameters"][name] = fitted.*(problem.free()[i].info->member);
  }
  std::string logs;
  for (const FitLog& log : problem.logs()) logs += (logs.empty() ? "" : ", ") + log.path;
  j["description"] =
      o.design + " with " + (fitted_names.empty() ? "no parameter" : fitted_names) + " fitted to " +
      logs + " by drivesweep fit (fit.json has their standard errors)" +
      (kept_names.empty() ? ""
                          : "; " + kept_names + " kept, as the logs cannot identify them, " +
                                (fitted_names.empty() ? "the time offsets" : "the others") +
                                " fitted with them held");
  return j.dump(2) + "\n";
}

// Writes the files, all or none: false, nothing written, when `stop` was set before they were.
bool write_outputs(const FitProblem& problem, const FitOutcome& outcome, const DesignInput& in,
                   const FitOptions& o, const std::atomic<bool>& stop) {
  prepare_output_folder(o.out);
  OutputSet files(o.out);
  files.write("fit.json", fit_json(problem, outcome).dump(2) + "\n");
  if (outcome.writes_fitted_design()) {
    files.write("fitted-design.json", fitted_design(problem, outcome, in, o));
  }
  PlotOutcome plots;
  if (o.no_plots) {
    plots.problem = "--no-plots";
  } else {
    PlotPlan plan;
    plan.data = fit_plot_data(problem, outcome);
    for (std::size_t l = 0; l < problem.logs().size(); ++l) {
      plan.images.push_back({log_plot_file(l), problem.logs()[l].path, ""});
      plan.images.push_back({residual_plot_file(l), problem.logs()[l].path, ""});
    }
    draw_plan(plan, files, &stop, plots);
  }
  files.write("fit.md", fit_markdown(problem, outcome, plots.problem));
  if (stop.load() || plots.interrupted) return false;
  files.commit();
  if (!plots.problem.empty() && !o.no_plots) {
    std::cerr << "warning: plots not drawn: " << plots.problem << "\n";
  }
  const std::filesystem::path dir(o.out);
  std::cout << "\nWrote " << (dir / "fit.json").string() << ", ";
  if (outcome.writes_fitted_design()) std::cout << (dir / "fitted-design.json").string() << ", ";
  std::cout << (dir / "fit.md").string();
  if (!plots.images.empty()) std::cout << " and " << plots.images.size() << " plots";
  std::cout << "\n";
  return true;
}

// The fit and its judgement (held_refit.hpp), with a progress line on stderr at a terminal:
// "3 of 8 starts  1,234 evaluations".
void fit_with_progress(FitProblem& problem, FitOutcome& outcome, const std::atomic<bool>& stop) {
  std::optional<ProgressBar> bar;
  FitControl control;
  control.stop = &stop;
  control.progress = [&bar](const FitProgress& p) {
    if (!bar) bar.emplace(p.runs, ::isatty(STDERR_FILENO) != 0, "starts");
    bar->set_total(p.runs);  // a refit with parameters held adds its starts
    if (bar->due()) {
      bar->update(p.run, group_digits(static_cast<std::uint64_t>(p.evaluations)) + " evaluations");
    }
  };
  fit_and_judge(problem, outcome, control);
}

// `during`: "the fit stopped after 1,234 evaluations", "while drawing the plots".
int interrupted(const std::string& during) {
  std::cerr << "interrupted: " << during << "; nothing was written\n";
  return kExitInterrupted;
}

std::string stopped_after(const LeastSquaresFit& fit) {
  return "the fit stopped after " + std::to_string(fit.evaluations) + " evaluations";
}

int run_fit(const FitOptions& o) {
  const std::atomic<bool>& stop = install_interrupt_flag();
  check_options(o);
  // Before the fit, so that a bad --out costs no fit; the folder is made only when written.
  check_output_folder(o.out, {"fit.json", "fitted-design.json", "fit.md"});
  DesignInput in = load_design_input(o.design, every_parameter_name());
  const std::vector<std::string> names = free_names(o, in.settings.model);
  std::vector<FreeParameter> free = free_parameters(names, in);
  print_warnings(in.warnings);
  std::vector<FitLog> logs = read_logs(o, in.settings.model, free.size());
  FitProblem problem(in.design, in.settings, std::move(free), std::move(logs), o.until_s);
  FitOutcome outcome;
  outcome.design_source = o.design;
  outcome.settings.seed = o.seed;
  outcome.accept_bounds = o.accept_bounds;
  fit_with_progress(problem, outcome, stop);
  if (outcome.fit.interrupted || stop.load()) return interrupted(stopped_after(outcome.fit));
  std::cout << fit_summary(problem, outcome);
  if (!write_outputs(problem, outcome, in, o, stop)) {
    return interrupted("while writing the files and drawing the plots");
  }
  return outcome.writes_fitted_design() ? kExitOk : kExitNoTrustedFit;
}

}  // namespace

void setup_fit(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<FitOptions>();
  CLI::App* sub = app.add_subcommand(
      "fit", "Fit a design's unmeasured parameters (mu, s, eta, resistances) to logged sprints");
  sub->add_option("logs", opts->logs, "Logged sprints, CSV (docs/fitting.md, \"Logging a sprint\")")
      ->required();
  sub->add_option("--design", opts->design, "The design: its known parameters and the model")
      ->required();
  sub->add_option("--free", opts->free,
                  "The parameters to fit, NAME,... (spec model: friction_coefficient, "
                  "speed_factor, drivetrain_efficiency; physical: friction_coefficient, "
                  "drivetrain_efficiency, motor_resistance_ohm, battery_resistance_ohm)")
      ->delimiter(',');
  sub->add_option("--out", opts->out, "Output folder (fit)");
  sub->add_option("--pole-pairs", opts->pole_pairs, "The motor's pole pairs, for motor_erpm")
      ->check(kFinitePositive);
  sub->add_option("--until", opts->until_s, "Fit the samples up to this log time, s")
      ->check(kFinitePositive);
  sub->add_option("--seed", opts->seed, "Seed of the optimiser's starts (1)");
  sub->add_flag("--no-plots", opts->no_plots, "Write no PNGs");
  sub->add_flag("--accept-bounds", opts->accept_bounds,
                "Write fitted-design.json even when a fitted value is at its bound (still named), "
                "and exit 0");
  sub->callback([opts, &exit_code] { exit_code = run_fit(*opts); });
}

}  // namespace drivesweep::cli
