#include "drivesweep/report/plot_decimation.hpp"

#include <algorithm>

namespace drivesweep {

std::vector<std::size_t> plot_indices(std::span<const double> y, std::size_t max_points) {
  const std::size_t n = y.size();
  std::vector<std::size_t> out;
  if (n <= max_points) {
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = i;
    return out;
  }
  const std::size_t runs = std::max<std::size_t>(1, max_points / 2);
  for (std::size_t r = 0; r < runs; ++r) {
    const std::size_t first = r * n / runs, end = (r + 1) * n / runs;
    std::size_t low = first, high = first;
    for (std::size_t i = first + 1; i < end; ++i) {
      if (y[i] < y[low]) low = i;
      if (y[i] > y[high]) high = i;
    }
    out.push_back(std::min(low, high));
    if (high != low) out.push_back(std::max(low, high));
  }
  return out;
}

}  // namespace drivesweep
