#pragma once
// The batch evaluator's kernel, eight designs in vector lanes, as compute_metrics_batch sees it:
// one build per instruction set.

#include <cstddef>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"

namespace drivesweep::lanes {

struct LaneSettings {
  double total_time_s;
  double distance_m;  // NaN: no distance asked for
  bool rear_axle;
};

// Writes out[i] for the count <= kBatchLanes designs *designs[i] (the exact method), and returns
// the lanes it does not cover, bit i for design i: the caller computes those with
// compute_metrics.
using Kernel = unsigned (*)(const Design* const* designs, std::size_t count, const LaneSettings& s,
                            Metrics* out) noexcept;

// The same for a design in batch.count scenarios, into columns (every metric of lanes < count).
using ScenarioKernel = unsigned (*)(const ScenarioLanes& batch, const LaneSettings& s,
                                    MetricColumns& columns) noexcept;

// metrics_lanes_kernel.inc, built for the build's baseline (SSE2 on x86-64, NEON on aarch64)
// and, on x86-64, for AVX2 and AVX-512 (F, DQ, BW, VL, CD), each on its native registers
// (detail/native_lanes.hpp); only call a build the CPU supports.
unsigned kernel_baseline(const Design* const*, std::size_t, const LaneSettings&, Metrics*) noexcept;
unsigned scenario_kernel_baseline(const ScenarioLanes&, const LaneSettings&,
                                  MetricColumns&) noexcept;
#if DRIVESWEEP_LANE_KERNELS_X86
unsigned kernel_avx2(const Design* const*, std::size_t, const LaneSettings&, Metrics*) noexcept;
unsigned kernel_avx512(const Design* const*, std::size_t, const LaneSettings&, Metrics*) noexcept;
unsigned scenario_kernel_avx2(const ScenarioLanes&, const LaneSettings&, MetricColumns&) noexcept;
unsigned scenario_kernel_avx512(const ScenarioLanes&, const LaneSettings&, MetricColumns&) noexcept;
#endif

// The same for the physical model (metrics_lanes_physical.inc): the designs whose curve has no
// battery-limited segment and at most a flat segment before the full-duty one.
unsigned physical_kernel_baseline(const Design* const*, std::size_t, const LaneSettings&,
                                  Metrics*) noexcept;
unsigned physical_scenario_kernel_baseline(const ScenarioLanes&, const LaneSettings&,
                                           MetricColumns&) noexcept;
#if DRIVESWEEP_LANE_KERNELS_X86
unsigned physical_kernel_avx2(const Design* const*, std::size_t, const LaneSettings&,
                              Metrics*) noexcept;
unsigned physical_kernel_avx512(const Design* const*, std::size_t, const LaneSettings&,
                                Metrics*) noexcept;
unsigned physical_scenario_kernel_avx2(const ScenarioLanes&, const LaneSettings&,
                                       MetricColumns&) noexcept;
unsigned physical_scenario_kernel_avx512(const ScenarioLanes&, const LaneSettings&,
                                         MetricColumns&) noexcept;
#endif

}  // namespace drivesweep::lanes
