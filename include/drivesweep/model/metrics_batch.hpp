#pragma once
// compute_metrics for up to eight designs at once, bit for bit the same as one by one: the
// constants (eqs. 60-69) and the exact motion of the clamped motor curve (eqs. 57-59, 74-75)
// side by side in vector lanes, with AVX-512 or AVX2 where the CPU has them. The sweep's hot path.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// The kernel's vector width (detail/lanes.hpp's kLaneCount).
inline constexpr std::size_t kBatchLanes = 8;

// out[i] = compute_metrics(designs[i], s, distance_m, axle) for every i, with
// designs.size() == out.size() <= kBatchLanes. What the lanes do not cover is computed one by one
// by compute_metrics: the Euler method, the physical model, and motor curves made degenerate by
// underflow.
void compute_metrics_batch(std::span<const Design> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out,
                           Axle axle = Axle::front) noexcept;
// The same on designs wherever they are: out[i] for *designs[i] (no copy into an array).
void compute_metrics_batch(std::span<const Design* const> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out,
                           Axle axle = Axle::front) noexcept;

// Designs field by field, lane by lane: values[i][l] is field i (design_field_index) of lane l's.
struct DesignColumns {
  using LaneValues = std::array<double, kBatchLanes>;
  std::array<LaneValues, kDesignFieldCount> values{};

  void set_every_lane(const Design& d) noexcept;
  void set_lane(std::size_t lane, const Design& d) noexcept;
};

// Designs in scenarios, as the robust judge hands them over: lane l is lane l of *designs with
// its fields number fields[j] (design_field_index) set to values[j][l]. One design in up to
// kBatchLanes scenarios (the same design in every lane), or up to kBatchLanes designs in one
// scenario (its values in every lane). Lanes past `count` (1 <= count <= kBatchLanes) are
// computed and ignored: give them finite values (the last lane's, say).
struct ScenarioLanes {
  using LaneValues = DesignColumns::LaneValues;
  const DesignColumns* designs = nullptr;
  std::span<const std::size_t> fields;
  std::span<const LaneValues> values;  // one per field
  std::size_t count = 0;

  // Lane l's design.
  [[nodiscard]] Design design(std::size_t lane) const noexcept;
};

// The metrics of a batch's lanes, metric by metric (what the kernel's lanes hold, untransposed).
struct MetricColumns {
  std::array<std::array<double, kBatchLanes>, kMetricCount> values{};

  [[nodiscard]] double at(Metric m, std::size_t lane) const noexcept {
    return values[static_cast<std::size_t>(m)][lane];
  }
  [[nodiscard]] Metrics lane(std::size_t lane) const noexcept;
  void set_lane(std::size_t lane, const Metrics& m) noexcept;
};

// columns.at(m, l) = compute_metrics(batch.design(l), s, distance_m, axle)[m] for every metric m
// and lane l < batch.count, bit for bit, without a copy of the design per lane.
void compute_scenario_metrics_batch(const ScenarioLanes& batch, const SimulationSettings& s,
                                    std::optional<double> distance_m, MetricColumns& columns,
                                    Axle axle = Axle::front) noexcept;

// The builds of the lanes' kernel, one per instruction set: every one gives the same bits. The
// baseline is the build's own target (SSE2 on x86-64, NEON on aarch64); AVX2 and AVX-512 are
// built on x86-64 only. The batch above runs the one in use: the fastest this CPU supports
// unless use_lane_kernel chose another; tests run each.
enum class LaneKernel { baseline, avx2, avx512 };
inline constexpr std::size_t kLaneKernelCount = 3;
[[nodiscard]] std::vector<LaneKernel> supported_lane_kernels();  // baseline first, fastest last
[[nodiscard]] LaneKernel fastest_lane_kernel() noexcept;
[[nodiscard]] LaneKernel lane_kernel_in_use() noexcept;
// From now on the batch runs `kernel`, one of supported_lane_kernels() (before any batch runs on
// another thread).
void use_lane_kernel(LaneKernel kernel) noexcept;
// "baseline", "avx2", "avx512", and back (nullopt for another name).
[[nodiscard]] std::string_view lane_kernel_name(LaneKernel kernel) noexcept;
[[nodiscard]] std::optional<LaneKernel> lane_kernel_named(std::string_view name) noexcept;
// The same with a given kernel, one of supported_lane_kernels().
void compute_metrics_batch(std::span<const Design> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out, Axle axle,
                           LaneKernel kernel) noexcept;
void compute_metrics_batch(std::span<const Design* const> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out, Axle axle,
                           LaneKernel kernel) noexcept;
void compute_scenario_metrics_batch(const ScenarioLanes& batch, const SimulationSettings& s,
                                    std::optional<double> distance_m, MetricColumns& columns,
                                    Axle axle, LaneKernel kernel) noexcept;

}  // namespace drivesweep
