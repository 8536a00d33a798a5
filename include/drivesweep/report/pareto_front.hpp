#pragma once
// The Pareto front as reported: the archive's groups in order, with the knee point marked.
//
// Knee point: each Pareto metric is normalised over the front to [0, 1], 0 at the front's best
// value and 1 at its worst (a metric with one value on the front is 0 everywhere); the knee is
// the group nearest (Euclidean) to the utopia point (0, ..., 0), the first in order on a tie.
// It is the balanced compromise: no metric far from the best the front offers.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivesweep/report/pareto_archive.hpp"

namespace drivesweep {

struct ParetoFront {
  std::vector<ParetoMetric> metrics;
  std::vector<ParetoGroup> groups;  // ordered by the metrics, first metric first
  // An uncertain study's: each group's design at the nominal values (its group's metrics are
  // then its statistics across the scenarios, AxisStatistics); empty in a plain study.
  std::vector<Metrics> nominal;
  std::size_t knee = 0;       // index into groups; groups is empty only if none feasible
  std::uint64_t designs = 0;  // designs on the front: the groups' counts summed
  std::size_t cap = 0;
  std::uint64_t dropped_groups = 0;  // > 0: the cap was hit and the front is incomplete
};

[[nodiscard]] ParetoFront pareto_front(const ParetoArchive& archive);

// The index of the knee point of `groups` (see above); 0 when empty.
[[nodiscard]] std::size_t knee_point(const std::vector<ParetoGroup>& groups);

// The knee point's definition in one sentence, for report.md and results.json.
[[nodiscard]] const char* knee_point_definition() noexcept;

}  // namespace drivesweep
