#include "drivesweep/sweep/top_k.hpp"

#include <algorithm>

namespace drivesweep {

void TopK::insert(const RankedIndex& entry) {
  if (heap_.size() < k_) {
    heap_.push_back(entry);
    std::push_heap(heap_.begin(), heap_.end());
  } else {
    std::pop_heap(heap_.begin(), heap_.end());
    heap_.back() = entry;
    std::push_heap(heap_.begin(), heap_.end());
  }
}

void TopK::merge(const TopK& other) {
  for (const RankedIndex& e : other.heap_) offer(e.key, e.index);
}

std::vector<RankedIndex> TopK::sorted() const {
  std::vector<RankedIndex> out = heap_;
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace drivesweep
