#include "drivesweep/report/ranked_table.hpp"

#include <algorithm>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/part_columns.hpp"
#include "drivesweep/report/result_columns.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {

namespace {

// A row: `first`, the chosen `parts`, then `params` of d and `metrics` of m.
std::vector<std::string> row_of(std::string first, std::vector<std::string> parts,
                                const std::vector<const ParameterInfo*>& params,
                                const std::vector<Metric>& metrics, const Design& d,
                                const Metrics& m) {
  std::vector<std::string> row{std::move(first)};
  for (std::string& p : parts) row.push_back(std::move(p));
  for (const ParameterInfo* p : params) row.push_back(format_significant(d.*p->member, 6));
  for (Metric metric : metrics) row.push_back(table_cell(metric, m[metric]));
  return row;
}

// The parameters of the table: those that vary, and the robot's mass under a weight budget
// (the base plus the chosen parts).
std::vector<const ParameterInfo*> table_parameters(const Study& study) {
  std::vector<const ParameterInfo*> out = varying_parameters(study);
  const ParameterInfo* weight = find_parameter("total_weight_lb");
  if (study.constraints.weight && std::ranges::find(out, weight) == out.end()) {
    out.push_back(weight);
  }
  return out;
}

}  // namespace

TextTable ranked_columns(const Study& study, std::string first) {
  TextTable t;
  t.headers.push_back(std::move(first));
  const PartColumns parts(study);
  for (const std::size_t k : parts.kinds(true)) t.headers.push_back(parts.axis(k).part_kind);
  for (const ParameterInfo* p : table_parameters(study)) t.headers.emplace_back(p->label);
  for (Metric m : key_metrics(study)) t.headers.emplace_back(info(m).label);
  return t;
}

std::vector<std::string> ranked_row(const Study& study, std::string first, const Design& d,
                                    const Metrics& m, std::optional<std::uint64_t> grid_index) {
  const PartColumns parts(study);
  const auto kinds = parts.kinds(true);
  return row_of(std::move(first),
                grid_index ? parts.names_at(kinds, *grid_index) : parts.names_of(kinds, d),
                table_parameters(study), key_metrics(study), d, m);
}

TextTable ranked_table(const Study& study, const SweepResult& result, std::size_t top) {
  const PartColumns parts(study);
  const auto kinds = parts.kinds(true);
  const auto params = table_parameters(study);
  const auto metrics = key_metrics(study);
  TextTable t = ranked_columns(study, "rank");
  const std::size_t n = std::min(top, result.candidates.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Candidate& c = result.candidates[i];
    t.rows.push_back(row_of(std::to_string(c.rank), parts.names_at(kinds, c.grid_index), params,
                            metrics, c.design, c.metrics));
  }
  if (study.uncertainty && study.objective) {
    // The value ranked by and the nominal rank, after the rank.
    const Metric objective = study.objective->metric;
    t.headers.insert(
        t.headers.begin() + 1,
        {"nominal rank", statistic_label(study.objective->statistic, info(objective).label)});
    for (std::size_t i = 0; i < n; ++i) {
      const Candidate& c = result.candidates[i];
      t.rows[i].insert(t.rows[i].begin() + 1,
                       {nominal_rank_cell(c), table_cell(objective, c.robust->statistic)});
    }
  }
  return t;
}

}  // namespace drivesweep
