#include "drivesweep/report/pareto_front.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drivesweep {

ParetoFront pareto_front(const ParetoArchive& archive) {
  ParetoFront f;
  f.metrics = archive.metrics();
  f.groups = archive.sorted();
  f.knee = knee_point(f.groups);
  for (const ParetoGroup& g : f.groups) f.designs += g.count;
  f.cap = archive.cap();
  f.dropped_groups = archive.dropped_groups();
  return f;
}

std::size_t knee_point(const std::vector<ParetoGroup>& groups) {
  if (groups.empty()) return 0;
  const std::size_t n = groups.front().keys.size;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> best(n, kInf), worst(n, -kInf);
  for (const ParetoGroup& g : groups) {
    for (std::size_t i = 0; i < n; ++i) {
      const double k = g.keys.values[i];
      if (!std::isfinite(k)) continue;
      best[i] = std::min(best[i], k);
      worst[i] = std::max(worst[i], k);
    }
  }
  std::size_t knee = 0;
  double nearest = kInf;
  for (std::size_t j = 0; j < groups.size(); ++j) {
    double d2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double k = groups[j].keys.values[i];
      const double span = worst[i] - best[i];
      // Unknown or unreached values count as the worst (1); a metric with one value as 0.
      const double x = !std::isfinite(k) ? 1.0 : span > 0 ? (k - best[i]) / span : 0.0;
      d2 += x * x;
    }
    if (d2 < nearest) {
      nearest = d2;
      knee = j;
    }
  }
  return knee;
}

const char* knee_point_definition() noexcept {
  return "the design nearest the utopia point once each Pareto metric is scaled to [0, 1] over "
         "the front (0 = the front's best value, 1 = its worst): the balanced compromise";
}

}  // namespace drivesweep
