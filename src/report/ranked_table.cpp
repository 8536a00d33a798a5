#include "drivesweep/report/ranked_table.hpp"

#include <algorithm>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/report/result_columns.hpp"

namespace drivesweep {

TextTable ranked_table(const Study& study, const SweepResult& result, std::size_t top) {
  const auto params = varying_parameters(study);
  const auto metrics = key_metrics(study);
  TextTable t;
  t.headers.push_back("rank");
  for (const ParameterInfo* p : params) t.headers.emplace_back(p->label);
  for (Metric m : metrics) t.headers.emplace_back(info(m).label);
  const std::size_t n = std::min(top, result.candidates.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Candidate& c = result.candidates[i];
    std::vector<std::string> row{std::to_string(c.rank)};
    for (const ParameterInfo* p : params) row.push_back(format_significant(c.design.*p->member, 6));
    for (Metric m : metrics) row.push_back(table_cell(m, c.metrics[m]));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace drivesweep
