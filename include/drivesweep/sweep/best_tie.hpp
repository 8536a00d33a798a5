#pragma once
// How many feasible designs tie the best on the objective: the smallest objective key seen and
// how many designs have it. Streamed (a comparison per design); the merge of any split of the
// designs among threads gives the same count.

#include <cstdint>
#include <limits>

namespace drivesweep {

class BestTie {
 public:
  // n feasible designs of objective key `objective` (Evaluator::objective_key).
  void add(double objective, std::uint64_t n = 1) noexcept {
    if (objective < best_) {
      best_ = objective;
      count_ = n;
    } else if (objective == best_) {
      count_ += n;
    }
  }
  void merge(const BestTie& other) noexcept { add(other.best_, other.count_); }
  // The designs at the best objective key (0 when none was added).
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }

 private:
  double best_ = std::numeric_limits<double>::infinity();
  std::uint64_t count_ = 0;
};

}  // namespace drivesweep
