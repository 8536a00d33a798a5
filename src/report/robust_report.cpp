#include "drivesweep/report/robust_report.hpp"

#include <algorithm>
#include <sstream>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/text_table.hpp"

namespace drivesweep {
namespace {

std::string objective_name(const Study& study) {
  return std::string(to_string(study.objective->metric));
}

// A spread value for a table: as the metric's cells are, "-" where it is not finite.
std::string spread_cell(const Study& study, double value) {
  return table_cell(study.objective->metric, value);
}

std::string share_percent(double share) { return format_significant(100.0 * share, 4) + " %"; }

// A continuous parameter's designs are not a grid's, so the nominal values rank none of them.
std::string nominal_rank_gap(const Study& study) {
  const bool continuous =
      std::ranges::any_of(study.axes, [](const ParameterAxis& a) { return a.continuous; });
  return continuous ? ", or the search's continuous parameters, which give no design a grid rank"
                    : "";
}

}  // namespace

std::string ranked_by(const Study& study) {
  std::string s = statistic_label(study.objective->statistic, objective_name(study)) + " across " +
                  format_value(study.uncertainty->scenario_count()) + " scenarios";
  if (const auto& then = study.objective->then) {
    s += ", a tie by the " +
         statistic_label(study.objective->statistic, std::string(to_string(then->metric))) +
         (then->maximize ? " (maximized)" : " (minimized)");
  }
  return s;
}

std::string robust_console_note(const Study& study) {
  if (!study.uncertainty || !study.objective) return "";
  return "Ranked by the " + ranked_by(study) + "; the other columns are at the nominal values\n";
}

std::string nominal_rank_cell(const Candidate& c) {
  return c.nominal_rank ? std::to_string(*c.nominal_rank) : "-";
}

std::string robust_markdown(const Study& study, const SweepResult& result,
                            const PlotOutcome& plots) {
  if (!study.uncertainty || !study.objective || result.candidates.empty()) return "";
  const std::string stat = to_string(*study.objective->statistic);
  TextTable t{{"rank", "nominal rank", "nominal", stat, "min", "mean", "p10", "p90", "max",
               "scenarios meeting every limit"},
              {}};
  for (const Candidate& c : result.candidates) {
    const RobustSpread& r = *c.robust;
    t.rows.push_back(
        {std::to_string(c.rank), nominal_rank_cell(c),
         spread_cell(study, c.metrics[study.objective->metric]), spread_cell(study, r.statistic),
         spread_cell(study, r.min), spread_cell(study, r.mean), spread_cell(study, r.p10),
         spread_cell(study, r.p90), spread_cell(study, r.max), share_percent(r.share_meeting)});
  }
  std::ostringstream out;
  out << "\n## Across the scenarios\n\n"
      << "The designs are ranked by the " << ranked_by(study)
      << " (percentiles by nearest rank, counted from the best value; a scenario in which the "
         "objective is not reached counts "
         "as its worst value). `"
      << objective_name(study)
      << "` at the nominal values and the rank there (among the designs feasible at the nominal "
         "values, counted over all of them; `-`: infeasible there"
      << nominal_rank_gap(study) << ") beside it; the spread is over every scenario.\n\n"
      << t.to_markdown();
  const bool drawn = std::any_of(plots.images.begin(), plots.images.end(), [](const PlotImage& i) {
    return i.file == kRobustSpreadPlotFile;
  });
  if (drawn) {
    out << "\nThe spread of the top designs is drawn in [" << kRobustSpreadPlotFile << "]("
        << kRobustSpreadPlotFile << ") (under Plots, below).\n";
  }
  return out.str();
}

std::vector<std::string> robust_csv_headers(const Study& study) {
  const std::string m = objective_name(study);
  return {"robust_" + m,
          m + "_min",
          m + "_mean",
          m + "_p10",
          m + "_p90",
          m + "_max",
          "share_of_scenarios_meeting_limits",
          "nominal_rank"};
}

std::vector<std::string> robust_csv_values(const Candidate& c) {
  const RobustSpread& r = *c.robust;
  std::vector<std::string> out;
  for (const double v : {r.statistic, r.min, r.mean, r.p10, r.p90, r.max}) {
    const auto finite = finite_or_none(v);
    out.push_back(finite ? format_value(*finite) : "");
  }
  out.push_back(format_value(r.share_meeting));
  out.push_back(c.nominal_rank ? std::to_string(*c.nominal_rank) : "");
  return out;
}

std::vector<std::string> robust_pareto_csv_headers(const Study& study) {
  std::vector<std::string> out;
  for (const ParetoMetric& m : study.report.pareto)
    out.push_back("robust_" + std::string(to_string(m.metric)));
  return out;
}

std::vector<std::string> robust_pareto_csv_values(const Study& study, const Metrics& values) {
  std::vector<std::string> out;
  for (const ParetoMetric& m : study.report.pareto) {
    const double v = values[m.metric];
    const auto finite = finite_or_none(v);
    out.push_back(info(m.metric).is_boolean ? (v != 0.0 ? "true" : "false")
                  : finite                  ? format_value(*finite)
                                            : "");
  }
  return out;
}

std::string robust_pareto_note(const Study& study) {
  const std::string stat = to_string(*study.objective->statistic);
  return "Each metric is its " + stat + " across the " +
         format_value(study.uncertainty->scenario_count()) +
         " scenarios, taken the unfavourable way for its direction (a scenario in which it is not "
         "reached counts as its worst value), and the front is of the designs that meet every "
         "limit as the ranking judges them; the nominal values are beside them.";
}

}  // namespace drivesweep
