#include "drivesweep/report/search_report.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/json_values.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/report/text_table.hpp"
#include "drivesweep/search/search_space.hpp"
#include "drivesweep/study/nlopt_algorithms.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// The objective's name; an uncertain study's is its statistic's ("worst time_to_distance_s").
std::string objective_name(const Study& study) {
  return statistic_label(study.objective->statistic, to_string(study.objective->metric));
}

// An uncertain study's point also shows its objective at the nominal values.
void add_nominal_objective(const Study& study, const Metrics& m, ordered_json& j) {
  if (study.uncertainty) j["nominal_objective"] = m[study.objective->metric];
}

bool takes_local(const SearchOptions& o) {
  const AlgorithmInfo* a = find_algorithm(o.algorithm);
  return a != nullptr && a->needs_local;
}

// How far the best buildable design is from the bound, in percent of the bound.
std::optional<double> gap_percent(const OptimizerReport& o, const SweepResult& s,
                                  const Study& study) {
  if (!o.relaxed_optimum || s.candidates.empty() || o.not_a_bound()) return std::nullopt;
  const double bound = o.relaxed_optimum->objective;
  const double buildable = ranked_value(study, s.candidates.front());
  if (bound == 0) return std::nullopt;
  return 100.0 * std::fabs(buildable - bound) / std::fabs(bound);
}

// "continuous optimum (a bound)" when every relaxation run converged; otherwise what it is.
std::string continuous_label(const OptimizerReport& o) {
  const auto why_not = o.not_a_bound();
  if (!why_not) return "continuous optimum (a bound)";
  return "best continuous point found (not a bound: " + *why_not + ")";
}

// Every parameter as a real number: the relaxation's tooth counts need not be whole.
ordered_json real_parameters_json(const Study& study, const Design& d) {
  ordered_json j = ordered_json::object();
  for (const ParameterInfo* p : result_parameters(study)) j[std::string(p->name)] = d.*p->member;
  return j;
}

ordered_json optional_number(std::optional<double> x) {
  if (x && std::isfinite(*x)) return *x;
  return nullptr;
}

ordered_json relaxation_json(const OptimizerReport& o) {
  ordered_json variables = ordered_json::array();
  for (const SearchVariable& v : o.variables) {
    ordered_json j{{"parameter", v.parameter->name},
                   {"kind", v.continuous ? "continuous" : "discrete, relaxed"},
                   {"from", v.lo},
                   {"to", v.hi}};
    if (!v.continuous) j["values"] = v.count;
    variables.push_back(std::move(j));
  }
  ordered_json eliminated = ordered_json::array();
  for (const Elimination& e : o.eliminations) {
    eliminated.push_back(
        {{"parameter", e.parameter->name}, {"by", to_string(e.by)}, {"rule", e.rule}});
  }
  ordered_json runs = ordered_json::array();
  for (const RunRecord& r : o.relaxation_runs) {
    runs.push_back({{"start", r.start},
                    {"termination", to_string(r.summary.termination)},
                    {"evaluations", r.summary.evaluations},
                    {"best_objective", optional_number(r.best_objective)},
                    {"message", r.summary.message}});
  }
  return {{"variables", variables},
          {"eliminated", eliminated},
          {"constraints", o.constraints},
          {"runs", runs}};
}

ordered_json buildable_json(const OptimizerReport& o) {
  ordered_json looked_up = ordered_json::array();
  for (const Elimination& e : o.lookups) {
    looked_up.push_back(
        {{"parameter", e.parameter->name}, {"by", to_string(e.by)}, {"rule", e.rule}});
  }
  ordered_json terminations = ordered_json::object();
  for (std::size_t t = 0; t < o.combination_terminations.size(); ++t) {
    if (o.combination_terminations[t] == 0) continue;
    terminations[std::string(to_string(static_cast<Termination>(t)))] =
        o.combination_terminations[t];
  }
  return {{"looked_up", looked_up},
          {"designs_judged", o.designs_judged},
          {"designs_checked", o.designs_checked},
          {"continuous_runs", o.combination_runs},
          {"run_terminations", terminations}};
}

ordered_json evaluations_json(const OptimizerReport& o) {
  ordered_json j{{"relaxation", o.relaxation_evaluations},
                 {"buildable", o.buildable_evaluations},
                 {"recheck", o.recheck_evaluations},
                 {"total", o.model_evaluations()}};
  if (o.strategy == SearchStrategy::continuous) return j;  // no grid to compare with
  // The raw grid of the discrete axes (the whole raw grid when nothing is continuous).
  j["raw_grid"] = o.raw_grid;
  j["fraction_of_raw_grid"] = static_cast<double>(o.model_evaluations()) / o.raw_grid_size;
  return j;
}

ordered_json point_json(const Study& study, const SearchPoint& p) {
  ordered_json j = {{"objective", p.objective}};
  add_nominal_objective(study, p.metrics, j);
  j["parameters"] = real_parameters_json(study, p.design);
  j["metrics"] = metrics_json(p.metrics, result_metrics(study));
  return j;
}

ordered_json best_buildable_json(const Study& study, const SearchResult& r) {
  if (r.sweep.candidates.empty()) return nullptr;
  const Candidate& c = r.sweep.candidates.front();
  ordered_json j = {
      {"rank", c.rank}, {"grid_index", c.grid_index}, {"objective", ranked_value(study, c)}};
  add_nominal_objective(study, c.metrics, j);
  j["gap_to_continuous_optimum_percent"] =
      optional_number(gap_percent(r.optimizer, r.sweep, study));
  j["parameters"] = parameters_json(c.design, result_parameters(study));
  j["metrics"] = metrics_json(c.metrics, result_metrics(study));
  return j;
}

ordered_json binding_json(const std::optional<Binding>& b) {
  if (!b) return nullptr;
  return {{"constraint", to_string(b->verdict)},
          {"description", b->description},
          {"detail", b->detail},
          {"reached", b->has_point ? optional_number(b->reached) : ordered_json(nullptr)}};
}

std::string strategy_text(const OptimizerReport& o) {
  switch (o.strategy) {
    case SearchStrategy::discrete:
      return "every varying parameter is a set of buildable values, so the buildable designs "
             "are found exactly: the parameters a constraint fixes are looked up instead of "
             "enumerated and each geometrically feasible design is evaluated once; NLopt "
             "optimises the continuous relaxation (every parameter over its range) from the "
             "best of them, for the bound";
    case SearchStrategy::mixed:
      return "NLopt optimises the continuous relaxation for the bound, then the continuous "
             "parameters of every combination of the buildable ones (the parameters a "
             "constraint fixes looked up, not enumerated)";
    case SearchStrategy::continuous:
      return "every varying parameter is continuous: NLopt optimises them directly, and the "
             "optimum is itself buildable";
  }
  return "";
}

void write_comparison(std::ostringstream& out, const Study& study, const SearchResult& r) {
  const OptimizerReport& o = r.optimizer;
  const SearchSpace space(study);
  TextTable t{{"design", objective_name(study)}, {}};
  if (study.uncertainty)
    t.headers.push_back("nominal " + std::string(to_string(study.objective->metric)));
  for (const SpaceAxis& a : space.axes()) t.headers.emplace_back(a.parameter->name);
  auto row = [&](const std::string& label, const Design& d, double objective, const Metrics& m) {
    std::vector<std::string> cells{label, format_cell(objective, 8)};
    if (study.uncertainty) cells.push_back(format_cell(m[study.objective->metric], 8));
    for (const SpaceAxis& a : space.axes()) cells.push_back(format_cell(d.*a.parameter->member, 6));
    t.rows.push_back(std::move(cells));
  };
  if (o.relaxed_optimum) {
    row(continuous_label(o), o.relaxed_optimum->design, o.relaxed_optimum->objective,
        o.relaxed_optimum->metrics);
  }
  if (!r.sweep.candidates.empty()) {
    const Candidate& c = r.sweep.candidates.front();
    row("best buildable (rank 1)", c.design, ranked_value(study, c), c.metrics);
  }
  if (t.rows.empty()) {
    out << "No feasible design was found.\n\n";
    return;
  }
  out << t.to_markdown() << "\n";
  if (auto gap = gap_percent(o, r.sweep, study)) {
    out << "The best buildable design is " << format_cell(*gap, 4)
        << " % from the continuous optimum.\n\n";
  }
}

void write_runs(std::ostringstream& out, const OptimizerReport& o) {
  if (o.relaxation_runs.empty()) return;
  TextTable t{{"start", "termination", "evaluations", "best objective"}, {}};
  for (const RunRecord& r : o.relaxation_runs) {
    std::string termination(to_string(r.summary.termination));
    if (r.summary.flagged()) termination += " (flagged success)";
    t.rows.push_back({r.start, termination, std::to_string(r.summary.evaluations),
                      r.best_objective ? format_cell(*r.best_objective, 8) : "-"});
  }
  out << "Relaxation runs:\n\n" << t.to_markdown() << "\n";
}

// "1234 of the budget of 2000 NLopt evaluations spent", and what a spent budget cut short.
std::string budget_text(const Study& study, const OptimizerReport& o) {
  std::string s = std::to_string(o.budget_spent) + " of the budget of " + std::to_string(o.budget) +
                  " NLopt evaluations spent";
  if (study.uncertainty) {
    s += " (each one design, judged in all " + format_value(study.uncertainty->scenario_count()) +
         " scenarios)";
  }
  if (!o.budget_reached()) return s;
  s += "; the budget was reached and the search stopped there";
  if (o.buildable_cut_short) s += ", before every combination of the buildable axes was judged";
  return s;
}

std::string evaluations_text(const Study& study, const OptimizerReport& o) {
  std::ostringstream out;
  out << o.model_evaluations() << " model evaluations"
      << (study.uncertainty ? ", each a design in one scenario" : "") << " (relaxation "
      << o.relaxation_evaluations << ", buildable " << o.buildable_evaluations << ", re-checks "
      << o.recheck_evaluations << ")";
  const double evaluations = static_cast<double>(o.model_evaluations());
  if (o.strategy == SearchStrategy::discrete) {
    out << ", " << format_significant(100.0 * evaluations / o.raw_grid_size, 3) << " % of the "
        << format_value(o.raw_grid_size) << " raw grid designs; " << o.designs_judged
        << " buildable designs judged, " << o.designs_checked << " geometric checks";
  } else if (o.strategy == SearchStrategy::mixed) {
    out << ", " << format_significant(evaluations / o.raw_grid_size, 3) << " per combination of "
        << "the discrete axes (" << format_value(o.raw_grid_size) << "); " << o.combination_runs
        << " NLopt runs on the continuous axes";
  }
  return out.str();
}

}  // namespace

std::string describe_search_settings(const SearchOptions& o) {
  std::string s = "NLopt " + o.algorithm;
  if (takes_local(o)) s += " with " + o.local_algorithm;
  return s + ", at most " + std::to_string(o.max_evaluations) +
         " evaluations in all its runs, relative tolerance " + format_value(o.relative_tolerance) +
         ", seed " + std::to_string(o.seed) + ", " + std::to_string(o.starts) + " starts";
}

std::string describe_binding(const Binding& b) {
  std::string s = b.description + " binds";
  if (!b.detail.empty()) s += ": " + b.detail;
  if (b.has_point && std::isfinite(b.reached)) {
    s += ": the closest the search came is " + format_significant(b.reached, 6);
  }
  return s;
}

ordered_json optimizer_json(const Study& study, const SearchResult& r) {
  const OptimizerReport& o = r.optimizer;
  const auto termination = o.termination();
  const RunRecord* best_run =
      o.relaxation_runs.empty()
          ? nullptr
          : &o.relaxation_runs[std::min(o.best_run, o.relaxation_runs.size() - 1)];
  return {
      {"method", "nlopt"},
      {"algorithm", o.options.algorithm},
      {"local_algorithm",
       takes_local(o.options) ? ordered_json(o.options.local_algorithm) : ordered_json(nullptr)},
      {"max_evaluations", o.budget},
      {"evaluations_spent", o.budget_spent},
      {"budget_reached", o.budget_reached()},
      {"buildable_search_cut_short", o.buildable_cut_short},
      {"relative_tolerance", o.options.relative_tolerance},
      {"seed", o.options.seed},
      {"starts", o.options.starts},
      {"strategy", to_string(o.strategy)},
      {"relaxation", relaxation_json(o)},
      {"buildable_search", buildable_json(o)},
      {"evaluations", evaluations_json(o)},
      {"termination", termination ? ordered_json(to_string(*termination)) : ordered_json(nullptr)},
      {"termination_flagged", termination == Termination::roundoff_limited},
      {"message", best_run ? best_run->summary.message : std::string()},
      {"interrupted", r.sweep.interrupted},
      {"continuous_optimum",
       o.relaxed_optimum ? point_json(study, *o.relaxed_optimum) : ordered_json(nullptr)},
      {"continuous_optimum_is_a_bound", o.relaxed_optimum && !o.not_a_bound()},
      {"best_buildable", best_buildable_json(study, r)},
      {"binding", binding_json(o.binding)}};
}

std::string search_results_json(const Study& study, const SearchResult& r,
                                const DesignReview& review) {
  const ordered_json grid_style = results_json_object(study, r.sweep, review);
  ordered_json out = ordered_json::object();
  for (auto it = grid_style.begin(); it != grid_style.end(); ++it) {
    out[it.key()] = it.value();
    if (it.key() == "counts") out["optimizer"] = optimizer_json(study, r);
  }
  if (!out.contains("optimizer")) out["optimizer"] = optimizer_json(study, r);
  return out.dump(2) + "\n";
}

std::string search_report_markdown(const Study& study, const SearchResult& r,
                                   const DesignReview& review) {
  const OptimizerReport& o = r.optimizer;
  std::ostringstream out;
  out << report_markdown(study, r.sweep, review) << "\n## Optimizer\n\n"
      << describe_search_settings(o.options) << ". Strategy: " << to_string(o.strategy) << ": "
      << strategy_text(o) << ".\n\n";
  write_comparison(out, study, r);
  if (!o.eliminations.empty() || !o.lookups.empty()) {
    out << "Fixed by a constraint instead of searched:\n\n";
    for (const Elimination& e : o.eliminations) out << "- relaxation: " << e.rule << "\n";
    for (const Elimination& e : o.lookups) out << "- buildable search: " << e.rule << "\n";
    out << "\n";
  }
  if (!o.constraints.empty()) {
    out << "Constraints given to NLopt: ";
    for (std::size_t i = 0; i < o.constraints.size(); ++i) {
      out << (i ? "; " : "") << o.constraints[i];
    }
    out << ".\n\n";
  }
  write_runs(out, o);
  out << "Cost: " << evaluations_text(study, o) << ".\n\nBudget: " << budget_text(study, o)
      << ".\n";
  if (o.binding) out << "\nNothing feasible: " << describe_binding(*o.binding) << ".\n";
  if (r.sweep.interrupted)
    out << "\n**The search was interrupted**; the results cover what it found.\n";
  return out.str();
}

namespace {

// An uncertain study's " (nominal 1.0143647)" after its statistic; "" for another.
std::string nominal_note(const Study& study, const Metrics& m) {
  if (!study.uncertainty) return "";
  return " (nominal " + format_cell(m[study.objective->metric], 8) + ")";
}

}  // namespace

std::string search_console_summary(const Study& study, const SearchResult& r) {
  const OptimizerReport& o = r.optimizer;
  std::ostringstream out;
  out << "Search: NLopt " << o.options.algorithm << ", " << to_string(o.strategy) << " strategy, "
      << o.options.starts << " starts";
  if (const auto t = o.termination()) out << "; best run: " << to_string(*t);
  out << "\nCost: " << evaluations_text(study, o) << "\nBudget: " << budget_text(study, o) << "\n";
  if (o.relaxed_optimum) {
    std::string label = continuous_label(o);
    label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));
    out << label << ": " << objective_name(study) << " "
        << format_cell(o.relaxed_optimum->objective, 8)
        << nominal_note(study, o.relaxed_optimum->metrics) << "\n";
  }
  if (!r.sweep.candidates.empty()) {
    out << "Best buildable design: " << objective_name(study) << " "
        << format_cell(ranked_value(study, r.sweep.candidates.front()), 8)
        << nominal_note(study, r.sweep.candidates.front().metrics);
    if (auto gap = gap_percent(o, r.sweep, study)) {
      out << " (" << format_cell(*gap, 4) << " % from the bound)";
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace drivesweep
