#pragma once
// The K best designs offered, by (rank key, grid index) as TopK orders them, each kept with its
// design and metrics so that no model evaluation is repeated to list them. Memory: O(K).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"

namespace drivesweep {

class TopDesigns {
 public:
  struct Entry {
    double key = 0;
    std::uint64_t index = 0;
    Design design;
    Metrics metrics;
  };

  explicit TopDesigns(std::size_t k) : k_(k) {}

  void offer(double key, std::uint64_t index, const Design& d, const Metrics& m) {
    if (k_ == 0) return;
    if (heap_.size() == k_) {
      if (!before(key, index, heap_.front())) return;
      std::pop_heap(heap_.begin(), heap_.end(), worse_on_top);
      heap_.back() = Entry{key, index, d, m};
    } else {
      heap_.push_back(Entry{key, index, d, m});
    }
    std::push_heap(heap_.begin(), heap_.end(), worse_on_top);
  }

  // Best first.
  [[nodiscard]] std::vector<Entry> sorted() const {
    std::vector<Entry> out = heap_;
    std::sort(out.begin(), out.end(), worse_on_top);
    return out;
  }

 private:
  static bool before(double key, std::uint64_t index, const Entry& e) noexcept {
    return key < e.key || (key == e.key && index < e.index);
  }
  // Heap order: the worst kept entry on top; as a sort order, best first.
  static bool worse_on_top(const Entry& a, const Entry& b) noexcept {
    return before(a.key, a.index, b);
  }

  std::size_t k_;
  std::vector<Entry> heap_;
};

}  // namespace drivesweep
