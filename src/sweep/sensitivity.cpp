#include "drivesweep/sweep/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <tuple>

#include "drivesweep/sweep/evaluator.hpp"

namespace drivesweep {
namespace {

// The design evaluated with one parameter changed, the model run once: metrics always (also
// when the geometry fails, where the sweep computes none), the verdict as the sweep judges it.
SensitivityCase evaluate_changed(const Study& study, const Evaluator& evaluator, Design d,
                                 const ParameterInfo* p, double value) {
  d.*p->member = value;
  SensitivityCase c;
  c.parameter = p;
  c.value = value;
  c.metrics = compute_metrics(d, study.simulation, study.distance_m);
  c.verdict = evaluator.geometric_verdict_with_belt_metrics(d, c.metrics);
  if (c.verdict == Verdict::feasible) c.verdict = evaluator.judge(c.metrics).verdict;
  c.objective = c.metrics[study.objective->metric];
  return c;
}

// Whether two objective values differ by no more than kSensitivityTieTolerance of the first.
bool within_tolerance(double reference, double value) noexcept {
  return std::fabs(value - reference) <= kSensitivityTieTolerance * std::fabs(reference);
}

// `order` sorts the rows of column k: each run of feasible rows whose objectives lie within the
// tolerance of the run's first goes back to the nominal order (a difference below it is a tie).
void keep_order_within_tolerance(const std::vector<SensitivityRow>& rows, std::size_t k,
                                 std::vector<std::size_t>& order) {
  auto feasible = [&](std::size_t r) { return rows[r].cases[k].verdict == Verdict::feasible; };
  for (std::size_t begin = 0; begin < order.size() && feasible(order[begin]);) {
    const double reference = rows[order[begin]].cases[k].objective;
    std::size_t end = begin + 1;
    while (end < order.size() && feasible(order[end]) &&
           within_tolerance(reference, rows[order[end]].cases[k].objective)) {
      ++end;
    }
    const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
    std::sort(first, order.begin() + static_cast<std::ptrdiff_t>(end),
              [&](std::size_t a, std::size_t b) { return rows[a].rank < rows[b].rank; });
    begin = end;
  }
}

// Ranks column `k` of the table among its rows (see sensitivity.hpp).
void rank_column(std::vector<SensitivityRow>& rows, std::size_t k, const Evaluator& evaluator) {
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto sort_key = [&](std::size_t r) {
    const SensitivityCase& c = rows[r].cases[k];
    return std::tuple(c.verdict != Verdict::feasible, evaluator.rank_key(c.metrics), rows[r].rank);
  };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return sort_key(a) < sort_key(b); });
  keep_order_within_tolerance(rows, k, order);
  for (std::size_t i = 0; i < order.size(); ++i) rows[order[i]].cases[k].rank = i + 1;
}

void find_worst(SensitivityRow& row, const Evaluator& evaluator) {
  row.worst_objective = row.objective;
  row.worst_objective_case = row.cases.size();
  row.worst_rank = row.rank;
  double worst_key = evaluator.objective_key(row.objective);
  for (std::size_t k = 0; k < row.cases.size(); ++k) {
    const SensitivityCase& c = row.cases[k];
    const double key = evaluator.objective_key(c.objective);
    if (key > worst_key) {
      worst_key = key;
      row.worst_objective = c.objective;
      row.worst_objective_case = k;
    }
    row.worst_rank = std::max(row.worst_rank, c.rank);
  }
}

}  // namespace

SensitivityTable compute_sensitivity(const Study& study, const std::vector<Candidate>& candidates) {
  SensitivityTable t;
  t.ranges = study.report.sensitivity;
  const Evaluator evaluator(study);
  for (const Candidate& cand : candidates) {
    SensitivityRow row;
    row.rank = cand.rank;
    row.grid_index = cand.grid_index;
    row.objective = cand.metrics[study.objective->metric];
    for (const SensitivityRange& r : t.ranges) {
      row.cases.push_back(evaluate_changed(study, evaluator, cand.design, r.parameter, r.low));
      row.cases.push_back(evaluate_changed(study, evaluator, cand.design, r.parameter, r.high));
    }
    t.rows.push_back(std::move(row));
  }
  for (std::size_t k = 0; k < 2 * t.ranges.size(); ++k) rank_column(t.rows, k, evaluator);
  for (SensitivityRow& row : t.rows) find_worst(row, evaluator);
  return t;
}

}  // namespace drivesweep
