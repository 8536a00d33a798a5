// The batch kernel built for the x86-64 baseline (or the build's own target).
#define DRIVESWEEP_LANE_KERNEL kernel_baseline
#define DRIVESWEEP_PHYSICAL_LANE_KERNEL physical_kernel_baseline
#define DRIVESWEEP_SCENARIO_LANE_KERNEL scenario_kernel_baseline
#define DRIVESWEEP_PHYSICAL_SCENARIO_LANE_KERNEL physical_scenario_kernel_baseline
#include "model/metrics_lanes_kernel.inc"
#include "model/metrics_lanes_physical.inc"
