// The batch kernel built for AVX2 (CMakeLists.txt sets the flags).
#define DRIVESWEEP_LANE_KERNEL kernel_avx2
#define DRIVESWEEP_PHYSICAL_LANE_KERNEL physical_kernel_avx2
#define DRIVESWEEP_SCENARIO_LANE_KERNEL scenario_kernel_avx2
#define DRIVESWEEP_PHYSICAL_SCENARIO_LANE_KERNEL physical_scenario_kernel_avx2
#include "model/metrics_lanes_kernel.inc"
#include "model/metrics_lanes_physical.inc"
