#pragma once
// A series cut to a bounded number of points for a plot: of each of max_points / 2 equal runs of
// consecutive samples, the sample with the least value and the one with the greatest, in their
// order, so that the plot keeps the series' envelope (a spike stays) at any length of log. The
// same series gives the same points.

#include <cstddef>
#include <span>
#include <vector>

namespace drivesweep {

// The most points a series of a plot's data holds.
inline constexpr std::size_t kMostPlotPoints = 2000;

// The indices of `y` to plot, ascending: every index when y has at most max_points (>= 2).
[[nodiscard]] std::vector<std::size_t> plot_indices(std::span<const double> y,
                                                    std::size_t max_points = kMostPlotPoints);

}  // namespace drivesweep
