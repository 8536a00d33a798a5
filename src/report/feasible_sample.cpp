#include "drivesweep/report/feasible_sample.hpp"

#include <algorithm>

namespace drivesweep {
namespace {

// splitmix64's finaliser: grid indices spread evenly over 64 bits.
std::uint64_t mix(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool before(const FeasibleSample::Entry& a, const FeasibleSample::Entry& b) noexcept {
  return a.hash < b.hash || (a.hash == b.hash && a.index < b.index);
}

}  // namespace

void FeasibleSample::observe(std::uint64_t grid_index, const Metrics& m) {
  offer(Entry{mix(grid_index), grid_index, m});
}

void FeasibleSample::offer(const Entry& e) {
  if (size_ == 0) return;
  if (heap_.size() < size_) {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), before);
  } else if (before(e, heap_.front())) {
    std::pop_heap(heap_.begin(), heap_.end(), before);
    heap_.back() = e;
    std::push_heap(heap_.begin(), heap_.end(), before);
  }
}

void FeasibleSample::merge(const FeasibleSample& other) {
  for (const Entry& e : other.heap_) offer(e);
}

std::vector<FeasibleSample::Entry> FeasibleSample::sorted() const {
  std::vector<Entry> out = heap_;
  std::sort(out.begin(), out.end(),
            [](const Entry& a, const Entry& b) { return a.index < b.index; });
  return out;
}

}  // namespace drivesweep
