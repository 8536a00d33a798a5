#include "drivesweep/search/point_tracker.hpp"

namespace drivesweep {

void PointTracker::offer(const Design& d, bool feasible, double objective, double secondary,
                         const std::vector<double>& g, const std::function<Metrics()>& metrics,
                         const std::function<double(std::size_t)>& reached) {
  if (feasible) {
    offer_feasible(d, objective, secondary, metrics);
    return;
  }
  if (best_) return;  // the closest infeasible point only matters while nothing is feasible
  std::size_t worst = g.size();
  double violation = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i] > violation) {
      violation = g[i];
      worst = i;
    }
  }
  if (closest_ && !(violation < closest_violation_)) return;
  closest_violation_ = violation;
  const Metrics m = metrics();
  if (worst < g.size()) {
    const ProblemConstraint& c = constraints_[worst];
    closest_ = Binding{c.verdict, c.limit, c.description, "", reached(worst), true, d, m};
  } else {  // every constraint met: the distance is not reached within total_time_s
    closest_ = Binding{Verdict::unreachable,
                       0,
                       "unreachable (the distance is not covered within total_time_s)",
                       "",
                       m[Metric::time_to_distance_s],
                       true,
                       d,
                       m};
  }
}

void PointTracker::offer_feasible(const Design& d, double objective, double secondary,
                                  const std::function<Metrics()>& metrics) {
  if (budget_ != nullptr) budget_->offer_feasible(objective);
  // Without a "then" the exact objective decides (the first point found keeps a tie); with
  // one, the objective to the ranking's resolution and then the "then" metric, as a grid ranks.
  const RankKey key =
      study_.objective->then
          ? RankKey{evaluator_.objective_key(objective), evaluator_.secondary_key(secondary)}
          : RankKey{study_.objective->maximize ? -objective : objective};
  if (!best_ || key < best_key_) {
    best_ = SearchPoint{d, metrics(), objective, secondary};
    best_key_ = key;
  }
}

}  // namespace drivesweep
