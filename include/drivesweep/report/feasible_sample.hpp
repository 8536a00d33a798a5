#pragma once
// A bounded, deterministic sample of the feasible designs' metrics: the context points of the
// Pareto scatter. It keeps the `size` designs whose grid index hashes smallest
// (splitmix64), all of them when there are fewer, so the sample is the same whatever the split
// of the grid among threads, and memory stays at `size` entries.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivesweep/model/metrics.hpp"

namespace drivesweep {

inline constexpr std::size_t kFeasibleSampleSize = 2000;

class FeasibleSample {
 public:
  struct Entry {
    std::uint64_t hash = 0;
    std::uint64_t index = 0;
    Metrics metrics;
  };

  explicit FeasibleSample(std::size_t size = kFeasibleSampleSize) : size_(size) {}

  void observe(std::uint64_t grid_index, const Metrics& m);
  void merge(const FeasibleSample& other);
  // The kept designs in grid order.
  [[nodiscard]] std::vector<Entry> sorted() const;

 private:
  void offer(const Entry& e);
  std::size_t size_;
  std::vector<Entry> heap_;  // max-heap on (hash, index): the first to go on top
};

}  // namespace drivesweep
