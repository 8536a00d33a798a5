#pragma once
// What a design's scenarios add up to, and the one tally that adds them up, for one design whose
// scenarios fill a batch's lanes or for a batch of designs side by side, one scenario at a time.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// One metric's running values across a design's scenarios.
struct ValueStats {
  double sum = 0, min = 0, max = 0;
  std::vector<double> values;  // only when kept
};

// Per limit, the scenarios it held in, and those in which it held with the objective reached;
// the scenarios meeting every limit and reaching the objective; the objective's sum, extremes
// and values (only when kept).
struct ScenarioStats {
  std::vector<std::uint64_t> held, held_and_reached;
  std::uint64_t meeting = 0;
  double sum = 0, min = 0, max = 0;
  std::vector<double> values;
  bool values_kept = false;
  ValueStats secondary;  // the "then" metric's, when the study names one
};

// The value a scenario that does not reach the objective counts as: the worst there is.
[[nodiscard]] constexpr double unreached_value(bool maximize) noexcept {
  return maximize ? -std::numeric_limits<double>::infinity()
                  : std::numeric_limits<double>::infinity();
}

// Tallies the scenarios of up to kBatchLanes designs (design s into stats[s]) in scenario order:
// add(s, columns, l) counts lane l of a batch's metrics as design s's next scenario. One
// design's scenarios come a batch at a time (lanes 0 to n - 1, all design 0); a batch of designs
// comes one scenario at a time (lane l design l). The running values stay in the tally until
// finish().
class ScenarioTally {
 public:
  ScenarioTally(std::span<const MetricLimit> limits, Metric objective, bool maximize,
                const ThenObjective* then, bool keep_values, std::span<ScenarioStats> stats);

  void add(std::size_t design, const MetricColumns& columns, std::size_t lane);
  void finish() noexcept;

 private:
  struct Running {
    std::uint64_t meeting = 0;
    double sum = 0;
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    double secondary_sum = 0;
    double secondary_low = std::numeric_limits<double>::infinity();
    double secondary_high = -std::numeric_limits<double>::infinity();
  };
  // The "then" metric's value, the worst there is where the objective is not reached or the
  // metric cannot be computed.
  void add_secondary(Running& r, ScenarioStats& stats, const MetricColumns& columns,
                     std::size_t lane, bool reached);

  std::span<const MetricLimit> limits_;
  std::size_t objective_;
  double unreached_;
  const ThenObjective* then_;
  std::span<ScenarioStats> stats_;
  std::array<Running, kBatchLanes> running_{};
};

}  // namespace drivesweep
