#include "drivesweep/report/review_markdown.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/review_files.hpp"
#include "drivesweep/report/robust_report.hpp"
#include "drivesweep/report/text_table.hpp"

namespace drivesweep {
namespace {

std::string direction(const ParetoMetric& m) { return m.maximize ? "maximize" : "minimize"; }

const SensitivityRange* range_of(const Study& study, const ParameterInfo& p) {
  for (const SensitivityRange& r : study.report.sensitivity) {
    if (r.parameter == &p) return &r;
  }
  return nullptr;
}

// --- Pareto ----------------------------------------------------------------------------------

// The best rank among the ranked designs with exactly the group's values (as the front compares
// them: DesignReview::ranked_values), or "-".
std::string ranked_as(const ParetoFront& f, const ParetoGroup& g, const DesignReview& review,
                      const SweepResult& result) {
  for (std::size_t k = 0; k < review.ranked_values.size(); ++k) {
    if (pareto_keys(f.metrics, review.ranked_values[k]) == g.keys) {
      return "#" + std::to_string(result.candidates[k].rank);
    }
  }
  return "-";
}

// An uncertain study's metric columns hold the statistics (headed by the statistic), followed
// by the same metrics at the nominal values.
TextTable pareto_table(const Study& study, const ParetoFront& f, const DesignReview& review,
                       const SweepResult& result) {
  const auto params = varying_parameters(study);
  std::vector<Metric> metrics;
  for (const ParetoMetric& m : f.metrics) metrics.push_back(m.metric);
  if (study.objective &&
      std::find(metrics.begin(), metrics.end(), study.objective->metric) == metrics.end()) {
    metrics.push_back(study.objective->metric);
  }
  const bool robust = !f.nominal.empty();
  const std::optional<RobustStatistic> statistic =
      robust ? study.objective->statistic : std::nullopt;
  TextTable t{{"#", "knee", "ranked", "designs"}, {}};
  for (const ParameterInfo* p : params) t.headers.emplace_back(p->label);
  for (Metric m : metrics) t.headers.push_back(statistic_label(statistic, info(m).label));
  if (robust) {
    for (Metric m : metrics) t.headers.push_back("nominal " + std::string(info(m).label));
  }
  const std::size_t n = std::min(f.groups.size(), kMaxParetoRowsInReport);
  for (std::size_t i = 0; i < n; ++i) {
    const ParetoGroup& g = f.groups[i];
    std::vector<std::string> row{std::to_string(i + 1), i == f.knee ? "**knee**" : "",
                                 ranked_as(f, g, review, result), std::to_string(g.count)};
    for (const ParameterInfo* p : params) row.push_back(format_significant(g.design.*p->member, 6));
    for (Metric m : metrics) row.push_back(table_cell(m, g.metrics[m]));
    if (robust) {
      for (Metric m : metrics) row.push_back(table_cell(m, f.nominal[i][m]));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

void write_pareto(std::ostringstream& out, const Study& study, const ParetoFront& f,
                  const DesignReview& review, const SweepResult& result) {
  out << "## Pareto front\n\n";
  std::string over;
  for (const ParetoMetric& m : f.metrics) {
    over += std::string(over.empty() ? "" : ", ") + direction(m) + " " +
            std::string(to_string(m.metric));
  }
  if (f.groups.empty()) {
    out << "No feasible design, so no front (" << over << ").\n\n";
    return;
  }
  out << "The Pareto front of " << over << ": the feasible designs that no other feasible "
      << "design matches on all of these and beats on one. It holds "
      << format_count(static_cast<double>(f.designs), "design") << " in "
      << format_count(static_cast<double>(f.groups.size()), "group")
      << ": designs with identical values of these metrics (to about 12 significant digits) "
         "form one group, shown by its first design in grid order; \"designs\" counts the "
         "group and \"ranked\" gives its place in the ranked table, if it has one. Ordered by "
         "the metrics, first metric first.";
  if (!f.nominal.empty()) out << " " << robust_pareto_note(study);
  out << "\n\n";
  if (f.groups.size() == 1) {
    out << "**No trade-off here**: one group is at least as good as every other feasible "
           "design on every one of these metrics, so it is also the knee.\n\n";
  }
  out << "The **knee** point is " << knee_point_definition() << ".\n\n";
  if (f.dropped_groups > 0) {
    out << "**The Pareto archive hit its cap of " << f.cap << " groups**: " << f.dropped_groups
        << " groups were dropped (the last in grid order each time it was full), so this front "
           "is incomplete and, unlike the rest of this report, may differ with --jobs.\n\n";
  }
  out << pareto_table(study, f, review, result).to_markdown() << "\n";
  if (f.groups.size() > kMaxParetoRowsInReport) {
    out << "The first " << kMaxParetoRowsInReport << " of " << f.groups.size()
        << " groups; all are in " << kParetoCsvFile << " and results.json.\n\n";
  } else {
    out << "Every parameter and metric of each group's design is in " << kParetoCsvFile
        << " and results.json.\n\n";
  }
}

// --- sensitivity -------------------------------------------------------------------------------

std::string case_name(const SensitivityCase& c) {
  return std::string(c.parameter->label) + " = " + format_value(c.value);
}

std::string case_cell(Metric objective, const SensitivityCase& c) {
  std::string s = table_cell(objective, c.objective) + " (#" + std::to_string(c.rank) + ")";
  if (c.verdict != Verdict::feasible) s += " fails " + std::string(to_string(c.verdict));
  return s;
}

TextTable sensitivity_table(const Study& study, const SensitivityTable& t) {
  const Metric objective = study.objective->metric;
  const std::string label(info(objective).label);
  TextTable table{{"rank", "nominal " + label}, {}};
  for (const SensitivityRange& r : t.ranges) {
    table.headers.push_back(std::string(r.parameter->label) + " = " + format_value(r.low));
    table.headers.push_back(std::string(r.parameter->label) + " = " + format_value(r.high));
  }
  table.headers.push_back("worst " + label);
  table.headers.push_back("worst rank");
  for (const SensitivityRow& row : t.rows) {
    std::vector<std::string> cells{std::to_string(row.rank), table_cell(objective, row.objective)};
    for (const SensitivityCase& c : row.cases) cells.push_back(case_cell(objective, c));
    const bool nominal = row.worst_objective_case == row.cases.size();
    cells.push_back(
        table_cell(objective, row.worst_objective) + " (" +
        (nominal ? std::string("nominal") : case_name(row.cases[row.worst_objective_case])) + ")");
    cells.push_back("#" + std::to_string(row.worst_rank));
    table.rows.push_back(std::move(cells));
  }
  return table;
}

// "Does our pick stay the pick?", answered for the rank-1 design.
std::string pick_verdict(const SensitivityTable& t) {
  if (t.rows.empty()) return "No feasible design to test.";
  const SensitivityRow& pick = t.rows.front();
  std::string moves;
  for (std::size_t k = 0; k < pick.cases.size(); ++k) {
    const SensitivityCase& c = pick.cases[k];
    if (c.rank == 1 && c.verdict == Verdict::feasible) continue;
    const SensitivityRow* first = &pick;
    for (const SensitivityRow& r : t.rows) {
      if (r.cases[k].rank == 1) first = &r;
    }
    // How much better the new first is there, relative to the pick's value.
    const double gap = std::fabs(first->cases[k].objective - c.objective) / std::fabs(c.objective);
    moves += std::string(moves.empty() ? "" : "; ") + "at " + case_name(c) + " it ranks #" +
             std::to_string(c.rank) +
             (c.verdict != Verdict::feasible ? " and fails " + std::string(to_string(c.verdict))
                                             : std::string()) +
             " (#" + std::to_string(first->rank) + " is first there" +
             (std::isfinite(gap) && c.verdict == Verdict::feasible
                  ? ", better by " + format_significant(100 * gap, 2) + " %"
                  : std::string()) +
             ")";
  }
  if (moves.empty()) {
    return "**The rank-1 design stays the pick** at every value tried: first among these " +
           std::to_string(t.rows.size()) + " designs and within every constraint.";
  }
  return "**The rank-1 design does not always stay the pick**: " + moves + ".";
}

void write_sensitivity(std::ostringstream& out, const Study& study, const SensitivityTable& t) {
  out << "## Sensitivity to the assumptions\n\n"
      << "Each ranked design evaluated again with one parameter changed at a time (the others "
         "as designed): its "
      << to_string(study.objective->metric) << " there, and in brackets its rank among these "
      << t.rows.size()
      << " designs at that value. Designs that still meet every constraint rank first; "
         "\"fails X\" names the first constraint a changed design no longer meets. Values "
         "within "
      << format_significant(100 * kSensitivityTieTolerance, 2)
      << " % of each other (relative) tie: those designs keep their nominal order, so a "
         "difference below that is no rank change. The worst case is over the nominal value and "
         "every value tried.\n\n"
      << pick_verdict(t) << "\n\n"
      << sensitivity_table(study, t).to_markdown() << "\n";
}

// --- plots -----------------------------------------------------------------------------------

void write_plots(std::ostringstream& out, const PlotOutcome& plots, bool asked_for_plots) {
  out << "## Plots\n\n";
  if (!plots.requested) {
    out << (asked_for_plots ? "Asked for, but this kind of run does not draw them.\n"
                            : "Not asked for: set `\"report\": {\"plots\": true}` in the "
                              "study or run with `--plots`.\n");
    return;
  }
  if (!plots.problem.empty()) {
    out << "**Plots were asked for but not drawn**: " << plots.problem
        << (plots.interrupted ? ". The tables above are complete."
                              : ". The tables above are complete and the run did not fail for "
                                "this.");
    if (!plots.data_file.empty() && !plots.script.empty()) {
      out << " The plot data is in " << plots.data_file << "; "
          << (plots.interrupted ? "" : "once the tool is installed, ") << "`python3 "
          << plots.script << " " << plots.data_file << " .` run in this folder draws the plots.";
    }
    out << "\n\n";
  }
  for (const PlotImage& i : plots.images) {
    out << "### " << i.title << "\n\n![" << i.title << "](" << i.file << ")\n\n"
        << i.caption << "\n\n";
  }
  for (const std::string& s : plots.skipped) out << "- Not drawn: " << s << "\n";
}

}  // namespace

bool never_measured(const ParameterInfo& p, DriveModel model) noexcept {
  if (p.name == "drivetrain_efficiency" || p.name == "friction_coefficient") return true;
  if (model == DriveModel::spec) return p.name == "speed_factor";
  return p.name == "motor_resistance_ohm" || p.name == "battery_resistance_ohm";
}

std::string assumptions_markdown(const Study& study) {
  const DriveModel model = study.simulation.model;
  std::ostringstream out;
  out << "## Assumptions never measured\n\n"
      << (model == DriveModel::spec
              ? "The spec (Section 11.2) says these inputs are estimates that were never measured. "
              : "These inputs are estimates until measured: the drivetrain's efficiency and the "
                "friction (spec Section 11.2), the motor's winding resistance and the pack's "
                "resistance. ")
      << "Every result above and below depends on them.\n\n";
  TextTable t{{"parameter", "value in this study", "sensitivity range"}, {}};
  for (const ParameterInfo& p : parameter_table()) {
    if (!never_measured(p, model)) continue;
    const ParameterAxis* axis = study.axis(&p);
    const std::string value = axis != nullptr && axis->values.size() > 1
                                  ? "swept: " + axis->written
                                  : format_value(study.base.*p.member);
    const SensitivityRange* r = range_of(study, p);
    t.rows.push_back(
        {std::string(p.name), value,
         r ? format_value(r->low) + " to " + format_value(r->high) : std::string("not tested")});
  }
  out << t.to_markdown() << "\n";
  if (study.report.sensitivity.empty()) {
    out << "Add `\"report\": {\"sensitivity\": {\"friction_coefficient\": [0.7, 1.1], ...}}` "
           "to the study to see whether the ranking survives other values.\n\n";
  }
  return out.str();
}

std::string review_markdown(const Study& study, const SweepResult& result,
                            const DesignReview& review, const PlotOutcome& plots) {
  const ReportOptions& asked = study.report;
  if (asked.pareto.empty() && asked.sensitivity.empty() && !asked.plots && !plots.requested) {
    return {};  // a study without a "report" block: the page ends with the ranked table
  }
  std::ostringstream out;
  out << "\n";
  if (review.pareto) {
    write_pareto(out, study, *review.pareto, review, result);
  } else if (!asked.pareto.empty()) {
    out << "## Pareto front\n\nNot computed: only a grid run streams every feasible design "
           "through the Pareto archive.\n\n";
  }
  if (review.sensitivity) write_sensitivity(out, study, *review.sensitivity);
  write_plots(out, plots, asked.plots);
  return out.str();
}

}  // namespace drivesweep
