#pragma once
// The Pareto front of a sweep, streamed: the feasible designs that no other feasible design
// beats on every listed metric. Designs whose metric vectors are identical form one
// group (a count and the lowest grid index as representative), so a front reached by many
// parts combinations is listed once. The archive keeps only non-dominated groups, so its memory
// is bounded by the front's size, and it is capped: past the cap it drops the group with the
// highest grid index and says so (overflowed()).
//
// Metric values are compared after rounding to 40 bits of mantissa (about 12 significant
// digits), as the ranking does (Evaluator::objective_key): designs that differ only by round-off
// group instead of dominating each other by 1e-16.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/study/report_options.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// The archive's default cap, in groups: ~300 bytes each, so a few MB per worker thread.
inline constexpr std::size_t kParetoArchiveCap = 10000;

// x rounded to 40 bits of mantissa (the ranking's tie rule); NaN as +infinity (worst).
[[nodiscard]] double tie_rounded(double x) noexcept;

// A metric vector in "smaller is better" form: maximised metrics negated, values rounded to
// 40 bits of mantissa, NaN as +infinity (worst).
struct ParetoKeys {
  std::array<double, kMetricCount> values{};
  std::size_t size = 0;
  friend bool operator==(const ParetoKeys& a, const ParetoKeys& b) noexcept;
};
[[nodiscard]] ParetoKeys pareto_keys(const std::vector<ParetoMetric>& metrics,
                                     const Metrics& m) noexcept;
// a dominates b: no worse on every metric and better on at least one.
[[nodiscard]] bool dominates(const ParetoKeys& a, const ParetoKeys& b) noexcept;

struct ParetoGroup {
  ParetoKeys keys;
  std::uint64_t grid_index = 0;  // the lowest grid index of the group: its representative
  std::uint64_t count = 0;       // designs with exactly these metric values
  Design design;                 // the representative's
  Metrics metrics;
};

class ParetoArchive final : public FeasibleObserver {
 public:
  ParetoArchive(std::vector<ParetoMetric> metrics, std::size_t cap = kParetoArchiveCap);

  void observe(std::uint64_t grid_index, const Design& d, const Metrics& m) override;
  // Precondition: `other` is a ParetoArchive over the same metrics. The merged front (and each
  // group's count and representative) does not depend on how the designs were split.
  void merge(FeasibleObserver& other) override;
  void insert(const ParetoGroup& g);

  // The groups ordered by their keys (first metric first), ties impossible (keys are unique).
  [[nodiscard]] std::vector<ParetoGroup> sorted() const;
  [[nodiscard]] const std::vector<ParetoMetric>& metrics() const noexcept { return metrics_; }
  [[nodiscard]] std::size_t size() const noexcept { return groups_.size(); }
  [[nodiscard]] std::size_t cap() const noexcept { return cap_; }
  // True once a group was dropped for the cap: the front is then incomplete.
  [[nodiscard]] bool overflowed() const noexcept { return dropped_ > 0; }
  [[nodiscard]] std::uint64_t dropped_groups() const noexcept { return dropped_; }

 private:
  void drop_highest_index();

  std::vector<ParetoMetric> metrics_;
  std::size_t cap_;
  std::vector<ParetoGroup> groups_;  // mutually non-dominated, unordered
  std::uint64_t dropped_ = 0;
};

}  // namespace drivesweep
