#pragma once
// The batch evaluator's kernel, eight designs in vector lanes, as compute_metrics_batch sees it:
// the lanes' inputs and results, and one build of the kernel per instruction set.

#include <cstddef>

#include "drivesweep/model/lanes.hpp"
#include "drivesweep/model/metrics.hpp"

namespace drivesweep::lanes {

// One design per lane; lanes past the batch's size repeat its last design.
struct LaneDesigns {
  LaneDoubles weight_lb, mu, kv, volts, amps, speed_factor, efficiency, gear;
  LaneDoubles front_diameter_in, front_pulley, front_motor_pulley;
  LaneDoubles rear_diameter_in, rear_pulley, rear_motor_pulley;
  LaneDoubles front_pulley_inertia, rear_pulley_inertia, rotor_inertia;
  LaneDoubles cog_p, cog_q;
};

struct LaneSettings {
  double total_time_s;
  double distance_m;  // NaN: no distance asked for
  bool rear_axle;
};

struct LaneResults {
  LaneDoubles metric[kMetricCount];  // indexed by Metric
  LaneMask covered;                  // clear: the lane's design is left to compute_metrics
};

using Kernel = void (*)(const LaneDesigns&, const LaneSettings&, LaneResults&) noexcept;

// metrics_lanes_kernel.inc, built for the x86-64 baseline (SSE2) and, on x86-64, for AVX2 and
// AVX-512 (F, DQ, BW, VL, CD); only call a build the CPU supports.
void kernel_baseline(const LaneDesigns&, const LaneSettings&, LaneResults&) noexcept;
#if DRIVESWEEP_LANE_KERNELS_X86
void kernel_avx2(const LaneDesigns&, const LaneSettings&, LaneResults&) noexcept;
void kernel_avx512(const LaneDesigns&, const LaneSettings&, LaneResults&) noexcept;
#endif

}  // namespace drivesweep::lanes
