#pragma once
// Where a few designs (targets) stand among every feasible design of a run, counted exactly:
// for each target, how many feasible designs rank before it (ranks_before: the rank key, a tie
// to the smaller grid index). The designs are streamed; memory is O(targets); the counts are
// sums, so any split of the designs among threads merges to the same counts. A baseline's rank
// and the nominal ranks of an uncertain run's designs are counted so.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivesweep/sweep/top_k.hpp"

namespace drivesweep {

class RankTargets {
 public:
  RankTargets() = default;
  explicit RankTargets(const std::vector<RankedIndex>& targets) : sorted_(targets) {
    std::sort(sorted_.begin(), sorted_.end());
    for (const RankedIndex& t : targets) {
      position_.push_back(static_cast<std::size_t>(
          std::lower_bound(sorted_.begin(), sorted_.end(), t) - sorted_.begin()));
    }
    hits_.assign(sorted_.size() + 1, 0);
  }

  [[nodiscard]] bool empty() const noexcept { return sorted_.empty(); }

  // A feasible design: counted ahead of every target it ranks before (those from the first such
  // target on, the targets being sorted).
  void count(const RankKey& key, std::uint64_t index) noexcept {
    const RankedIndex design{key, index};
    const auto first = std::upper_bound(
        sorted_.begin(), sorted_.end(), design,
        [](const RankedIndex& d, const RankedIndex& t) { return ranks_before(d, t); });
    ++hits_[static_cast<std::size_t>(first - sorted_.begin())];
  }
  // Whether some target has this objective key (then its designs' secondary keys decide).
  [[nodiscard]] bool ties_objective(double objective) const noexcept {
    return std::any_of(sorted_.begin(), sorted_.end(),
                       [&](const RankedIndex& t) { return t.key.objective == objective; });
  }
  // n feasible designs of objective key `objective`, which no target has: counted ahead of every
  // target of a larger objective key, whatever their secondary keys and indices.
  void count_all(double objective, std::uint64_t n) noexcept {
    const auto first =
        std::upper_bound(sorted_.begin(), sorted_.end(), objective,
                         [](double o, const RankedIndex& t) { return o < t.key.objective; });
    hits_[static_cast<std::size_t>(first - sorted_.begin())] += n;
  }
  // Another part of the same run's designs.
  void merge(const RankTargets& other) noexcept {
    for (std::size_t i = 0; i < hits_.size() && i < other.hits_.size(); ++i) {
      hits_[i] += other.hits_[i];
    }
  }
  // The feasible designs counted before target i (in the order the targets were given).
  [[nodiscard]] std::uint64_t ahead(std::size_t i) const noexcept {
    std::uint64_t n = 0;
    for (std::size_t j = 0; j <= position_[i]; ++j) n += hits_[j];
    return n;
  }

 private:
  std::vector<RankedIndex> sorted_;    // the targets, best first
  std::vector<std::size_t> position_;  // of each target as given, in sorted_
  // hits_[j]: the designs whose first target ranked after them is sorted_[j] (j = size: none).
  std::vector<std::uint64_t> hits_;
};

}  // namespace drivesweep
