#include "drivesweep/search/evaluation_budget.hpp"

#include <utility>

namespace drivesweep {

EvaluationBudget::EvaluationBudget(std::uint64_t limit, bool maximize, Observer observer) noexcept
    : limit_(limit), maximize_(maximize), observer_(std::move(observer)) {}

bool EvaluationBudget::try_spend() {
  if (exhausted()) return false;
  ++spent_;
  if (observer_) observer_(*this);
  return true;
}

void EvaluationBudget::offer_feasible(double objective) noexcept {
  if (!best_ || (maximize_ ? objective > *best_ : objective < *best_)) best_ = objective;
}

}  // namespace drivesweep
