#include "drivesweep/report/plot_values.hpp"

#include <cmath>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {

nlohmann::ordered_json plot_number(double x) {
  if (!std::isfinite(x)) return nlohmann::ordered_json();
  return std::stod(format_significant(x, 6));
}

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

std::optional<BaselineView> baseline_view(const Study& study, const SweepResult& result) {
  if (!study.baseline || !result.baseline) return std::nullopt;
  const Evaluation& e = result.baseline->evaluation;
  if (fails_before_metrics(e.verdict)) return std::nullopt;
  return BaselineView{&study.baseline->design, &e.metrics};
}

std::string baseline_name(const SweepResult& result) {
  const BaselineStanding& b = *result.baseline;
  if (b.feasible() && b.ahead) return "baseline (rank " + std::to_string(*b.ahead + 1) + ")";
  if (b.feasible()) return "baseline";
  return "baseline (infeasible: " + std::string(to_string(b.evaluation.verdict)) + ")";
}

}  // namespace drivesweep
