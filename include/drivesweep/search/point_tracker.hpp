#pragma once
// The points a search keeps of the ones its problem judged: the best feasible point (by the
// objective, a tie by the "then" metric as the grid ranks) and, while there is none, the
// closest infeasible one with the constraint that binds there.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/search/evaluation_budget.hpp"
#include "drivesweep/search/search_outcome.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/rank_key.hpp"

namespace drivesweep {

class PointTracker {
 public:
  // `constraints`: the problem's, in the order of the values offer() is given (read when a
  // point is kept, so they may be filled after construction).
  PointTracker(const Study& study, const Evaluator& evaluator,
               const std::vector<ProblemConstraint>& constraints)
      : study_(study), evaluator_(evaluator), constraints_(constraints) {}

  // Told of every feasible point's objective while set; nullptr: none.
  void set_budget(EvaluationBudget* budget) noexcept { budget_ = budget; }

  // Keeps d if it is the best feasible point so far, or while there is none the closest (the
  // least greatest constraint value g): metrics() gives the point's nominal metrics, reached(i)
  // constraint i's value there, both asked only when the point is kept.
  void offer(const Design& d, bool feasible, double objective, double secondary,
             const std::vector<double>& g, const std::function<Metrics()>& metrics,
             const std::function<double(std::size_t)>& reached);

  [[nodiscard]] const std::optional<SearchPoint>& best() const noexcept { return best_; }
  // The closest infeasible point and the constraint that binds there (no longer updated once a
  // feasible point is kept).
  [[nodiscard]] const std::optional<Binding>& closest() const noexcept { return closest_; }

 private:
  void offer_feasible(const Design& d, double objective, double secondary,
                      const std::function<Metrics()>& metrics);

  const Study& study_;
  const Evaluator& evaluator_;
  const std::vector<ProblemConstraint>& constraints_;
  EvaluationBudget* budget_ = nullptr;
  std::optional<SearchPoint> best_;
  RankKey best_key_;
  std::optional<Binding> closest_;
  double closest_violation_ = 0;
};

}  // namespace drivesweep
