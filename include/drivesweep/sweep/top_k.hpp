#pragma once
// The K best (smallest key) entries seen, ties broken by the smaller grid index, so that any
// split of the grid among threads merges to the same result. Memory: O(K).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace drivesweep {

struct RankedIndex {
  double key = 0;
  std::uint64_t index = 0;
  friend bool operator<(const RankedIndex& a, const RankedIndex& b) noexcept {
    return a.key < b.key || (a.key == b.key && a.index < b.index);
  }
};

class TopK {
 public:
  explicit TopK(std::size_t k) : k_(k) { heap_.reserve(k); }

  void offer(double key, std::uint64_t index) {
    // Most offers in a large sweep lose to the worst kept entry: decide those here, inline.
    if (heap_.size() == k_ && (k_ == 0 || !(RankedIndex{key, index} < heap_.front()))) return;
    insert({key, index});
  }
  void merge(const TopK& other);
  // Best first.
  [[nodiscard]] std::vector<RankedIndex> sorted() const;
  [[nodiscard]] std::size_t size() const noexcept { return heap_.size(); }

 private:
  void insert(const RankedIndex& entry);  // when it belongs among the K best

  std::size_t k_;
  std::vector<RankedIndex> heap_;  // max-heap: the worst kept entry on top
};

}  // namespace drivesweep
