#include "drivesweep/model/metrics_batch.hpp"

#include <cassert>
#include <cstdint>
#include <limits>
#include <vector>

#include "drivesweep/model/lanes.hpp"
#include "model/metrics_lanes.hpp"

namespace drivesweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

lanes::Kernel kernel_of(LaneKernel k) noexcept {
  switch (k) {
#if DRIVESWEEP_LANE_KERNELS_X86
    case LaneKernel::avx512:
      return lanes::kernel_avx512;
    case LaneKernel::avx2:
      return lanes::kernel_avx2;
#else
    case LaneKernel::avx512:
    case LaneKernel::avx2:
#endif
    case LaneKernel::baseline:
      break;
  }
  return lanes::kernel_baseline;
}

lanes::LaneDesigns to_lanes(std::span<const Design> designs) noexcept {
  lanes::LaneDesigns lanes;
  for (std::size_t l = 0; l < kLaneCount; ++l) {
    const Design& d = designs[l < designs.size() ? l : designs.size() - 1];
    lanes.weight_lb[l] = d.total_weight_lb;
    lanes.mu[l] = d.friction_coefficient;
    lanes.kv[l] = d.motor_kv_rpm_per_volt;
    lanes.volts[l] = d.battery_voltage_v;
    lanes.amps[l] = d.current_limit_a;
    lanes.speed_factor[l] = d.speed_factor;
    lanes.efficiency[l] = d.drivetrain_efficiency;
    lanes.gear[l] = d.gearbox_reduction;
    lanes.front_diameter_in[l] = d.front_wheel_diameter_in;
    lanes.front_pulley[l] = d.front_pulley_teeth;
    lanes.front_motor_pulley[l] = d.front_motor_pulley_teeth;
    lanes.rear_diameter_in[l] = d.rear_wheel_diameter_in;
    lanes.rear_pulley[l] = d.rear_pulley_teeth;
    lanes.rear_motor_pulley[l] = d.rear_motor_pulley_teeth;
    lanes.front_pulley_inertia[l] = d.front_pulley_inertia_kg_m2;
    lanes.rear_pulley_inertia[l] = d.rear_pulley_inertia_kg_m2;
    lanes.rotor_inertia[l] = d.rotor_inertia_kg_m2;
    lanes.cog_p[l] = d.cog_from_rear_contact_in;
    lanes.cog_q[l] = d.cog_to_front_contact_in;
  }
  return lanes;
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
  compute_metrics_batch(designs, s, distance_m, out, axle, fastest_lane_kernel());
}

void compute_metrics_batch(std::span<const Design> designs, const SimulationSettings& s,
                           std::optional<double> distance_m, std::span<Metrics> out, Axle axle,
                           LaneKernel kernel) noexcept {
  assert(designs.size() == out.size() && designs.size() <= kBatchLanes);
  if (designs.empty()) return;
  if (s.method != Method::exact) {
    for (std::size_t i = 0; i < designs.size(); ++i) {
      out[i] = compute_metrics(designs[i], s, distance_m, axle);
    }
    return;
  }
  const lanes::LaneDesigns lanes = to_lanes(designs);
  const lanes::LaneSettings settings{s.total_time_s, distance_m ? *distance_m : kNaN,
                                     axle == Axle::rear};
  lanes::LaneResults results;
  kernel_of(kernel)(lanes, settings, results);
  for (std::size_t i = 0; i < designs.size(); ++i) {
    if (results.covered[i] == 0) {
      out[i] = compute_metrics(designs[i], s, distance_m, axle);
      continue;
    }
    for (std::size_t m = 0; m < kMetricCount; ++m) out[i].values[m] = results.metric[m][i];
  }
}

}  // namespace drivesweep
