#pragma once
// The objective evaluations one search may spend (the study's max_evaluations): every NLopt
// run of the search draws from it, and a run stops when it is spent. It also keeps the best
// feasible objective seen so far, for the progress display.

#include <cstdint>
#include <functional>
#include <optional>

namespace drivesweep {

class EvaluationBudget {
 public:
  // Called each time an evaluation is spent, before it is made (the search's progress display).
  using Observer = std::function<void(const EvaluationBudget&)>;

  explicit EvaluationBudget(std::uint64_t limit, bool maximize = false,
                            Observer observer = {}) noexcept;

  [[nodiscard]] std::uint64_t limit() const noexcept { return limit_; }
  [[nodiscard]] std::uint64_t spent() const noexcept { return spent_; }
  [[nodiscard]] std::uint64_t remaining() const noexcept { return limit_ - spent_; }
  [[nodiscard]] bool exhausted() const noexcept { return spent_ >= limit_; }
  // Spends one evaluation; false (and nothing spent) when none is left.
  bool try_spend();

  // The best feasible objective value offered so far (greatest when maximising).
  [[nodiscard]] const std::optional<double>& best() const noexcept { return best_; }
  void offer_feasible(double objective) noexcept;

 private:
  std::uint64_t limit_;
  std::uint64_t spent_ = 0;
  bool maximize_;
  std::optional<double> best_;
  Observer observer_;
};

}  // namespace drivesweep
