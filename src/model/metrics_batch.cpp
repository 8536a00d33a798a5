#include "drivesweep/model/metrics_batch.hpp"

#include <array>
#include <atomic>
#include <cassert>
#include <limits>
#include <vector>

#include "model/metrics_lanes.hpp"

namespace drivesweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One build's kernels: designs in lanes, and designs in scenarios, for either model.
struct TargetKernels {
  lanes::Kernel spec;
  lanes::ScenarioKernel spec_scenarios;
  lanes::Kernel physical;
  lanes::ScenarioKernel physical_scenarios;
};

// Every build's, by LaneKernel; off x86-64 only the baseline is built (and supported).
constexpr TargetKernels kBaselineKernels{lanes::kernel_baseline, lanes::scenario_kernel_baseline,
                                         lanes::physical_kernel_baseline,
                                         lanes::physical_scenario_kernel_baseline};
#if DRIVESWEEP_LANE_KERNELS_X86
constexpr std::array<TargetKernels, kLaneKernelCount> kTargetKernels{
    kBaselineKernels,
    TargetKernels{lanes::kernel_avx2, lanes::scenario_kernel_avx2, lanes::physical_kernel_avx2,
                  lanes::physical_scenario_kernel_avx2},
    TargetKernels{lanes::kernel_avx512, lanes::scenario_kernel_avx512,
                  lanes::physical_kernel_avx512, lanes::physical_scenario_kernel_avx512}};
#else
constexpr std::array<TargetKernels, kLaneKernelCount> kTargetKernels{
    kBaselineKernels, kBaselineKernels, kBaselineKernels};
#endif

const TargetKernels& kernels_of(LaneKernel k) noexcept {
  return kTargetKernels[static_cast<std::size_t>(k)];
}

constexpr std::array<std::string_view, kLaneKernelCount> kLaneKernelNames{"baseline", "avx2",
                                                                          "avx512"};

// The kernel use_lane_kernel chose, or -1: the fastest.
std::atomic<int> chosen_lane_kernel{-1};

lanes::LaneSettings lane_settings(const SimulationSettings& s, std::optional<double> distance_m,
                                  Axle axle) noexcept {
  return {s.total_time_s, distance_m ? *distance_m : kNaN, axle == Axle::rear};
}

}  // namespace

std::vector<LaneKernel> supported_lane_kernels() {
  std::vector<LaneKernel> out{LaneKernel::baseline};
#if DRIVESWEEP_LANE_KERNELS_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) out.push_back(LaneKernel::avx2);
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512cd")) {
    out.push_back(LaneKernel::avx512);
  }
#endif
  return out;
}

LaneKernel lane_kernel_in_use() noexcept {
  const int chosen = chosen_lane_kernel.load(std::memory_order_relaxed);
  return chosen < 0 ? fastest_lane_kernel() : static_cast<LaneKernel>(chosen);
}

void use_lane_kernel(LaneKernel kernel) noexcept {
  chosen_lane_kernel.store(static_cast<int>(kernel), std::memory_order_relaxed);
}

std::string_view lane_kernel_name(LaneKernel kernel) noexcept {
  return kLaneKernelNames[static_cast<std::size_t>(kernel)];
}

std::optional<LaneKernel> lane_kernel_named(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kLaneKernelCount; ++i) {
    if (kLaneKernelNames[i] == name) return static_cast<LaneKernel>(i);
  }
  return std::nullopt;
}

LaneKernel fastest_lane_kernel() noexcept {
  static const LaneKernel fastest = [] {
    try {
      return supported_lane_kernels().back();
    } catch (...) {  // no memory for the list: the baseline runs everywhere
      return LaneKernel::baseline;
    }
  }();
  return fastest;
}

void compute_metrics_batch(std::span<const Design> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out,
                           Axle axle) noexcept {
  compute_metrics_batch(designs, s, distance_m, out, axle, lane_kernel_in_use());
}

void compute_metrics_batch(std::span<const Design* const> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out,
                           Axle axle) noexcept {
  compute_metrics_batch(designs, s, distance_m, out, axle, lane_kernel_in_use());
}

void compute_metrics_batch(std::span<const Design> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out, Axle axle,
                           LaneKernel kernel) noexcept {
  assert(designs.size() <= kBatchLanes);
  std::array<const Design*, kBatchLanes> pointers{};
  for (std::size_t i = 0; i < designs.size(); ++i) pointers[i] = &designs[i];
  compute_metrics_batch(std::span(pointers).first(designs.size()), s, distance_m, out, axle,
                        kernel);
}

void compute_metrics_batch(std::span<const Design* const> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out, Axle axle,
                           LaneKernel kernel) noexcept {
  assert(designs.size() == out.size() && designs.size() <= kBatchLanes);
  if (designs.empty()) return;
  // The lanes compute either model's exact motion; Euler, and the match model's metrics, run one
  // design at a time.
  if (s.method != Method::exact || s.match_model_metrics) {
    for (std::size_t i = 0; i < designs.size(); ++i) {
      out[i] = compute_metrics(*designs[i], s, distance_m, axle);
    }
    return;
  }
  const TargetKernels& kernels = kernels_of(kernel);
  const unsigned uncovered = (s.model == DriveModel::physical ? kernels.physical : kernels.spec)(
      designs.data(), designs.size(), lane_settings(s, distance_m, axle), out.data());
  for (std::size_t i = 0; i < designs.size(); ++i) {
    if ((uncovered >> i & 1u) != 0) out[i] = compute_metrics(*designs[i], s, distance_m, axle);
  }
}

void DesignColumns::set_every_lane(const Design& d) noexcept {
  for (std::size_t i = 0; i < kDesignFieldCount; ++i) values[i].fill(design_field(d, i));
}

void DesignColumns::set_lane(std::size_t lane, const Design& d) noexcept {
  for (std::size_t i = 0; i < kDesignFieldCount; ++i) values[i][lane] = design_field(d, i);
}

Design ScenarioLanes::design(std::size_t lane) const noexcept {
  Design d;
  for (std::size_t i = 0; i < kDesignFieldCount; ++i) {
    set_design_field(d, i, designs->values[i][lane]);
  }
  for (std::size_t j = 0; j < fields.size(); ++j) set_design_field(d, fields[j], values[j][lane]);
  return d;
}

Metrics MetricColumns::lane(std::size_t lane) const noexcept {
  Metrics m;
  for (std::size_t i = 0; i < kMetricCount; ++i) m.values[i] = values[i][lane];
  return m;
}

void MetricColumns::set_lane(std::size_t lane, const Metrics& m) noexcept {
  for (std::size_t i = 0; i < kMetricCount; ++i) values[i][lane] = m.values[i];
}

void compute_scenario_metrics_batch(const ScenarioLanes& batch, const SimulationSettings& s,
                                    std::optional<double> distance_m, MetricColumns& columns,
                                    Axle axle) noexcept {
  compute_scenario_metrics_batch(batch, s, distance_m, columns, axle, lane_kernel_in_use());
}

void compute_scenario_metrics_batch(const ScenarioLanes& batch, const SimulationSettings& s,
                                    std::optional<double> distance_m, MetricColumns& columns,
                                    Axle axle, LaneKernel kernel) noexcept {
  assert(batch.count >= 1 && batch.count <= kBatchLanes &&
         batch.fields.size() == batch.values.size());
  // As compute_metrics_batch: the lanes compute the exact method, Euler runs lane by lane.
  unsigned uncovered = (1u << batch.count) - 1;
  if (s.method == Method::exact && !s.match_model_metrics) {
    const TargetKernels& kernels = kernels_of(kernel);
    uncovered =
        (s.model == DriveModel::physical ? kernels.physical_scenarios : kernels.spec_scenarios)(
            batch, lane_settings(s, distance_m, axle), columns);
  }
  for (std::size_t l = 0; l < batch.count; ++l) {
    if ((uncovered >> l & 1u) != 0) {
      columns.set_lane(l, compute_metrics(batch.design(l), s, distance_m, axle));
    }
  }
}

}  // namespace drivesweep
