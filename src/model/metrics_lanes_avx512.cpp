// The batch kernel built for AVX-512 F, DQ, BW, VL and CD (CMakeLists.txt sets the flags).
#define DRIVESWEEP_LANE_KERNEL kernel_avx512
#define DRIVESWEEP_PHYSICAL_LANE_KERNEL physical_kernel_avx512
#define DRIVESWEEP_SCENARIO_LANE_KERNEL scenario_kernel_avx512
#define DRIVESWEEP_PHYSICAL_SCENARIO_LANE_KERNEL physical_scenario_kernel_avx512
#include "model/metrics_lanes_kernel.inc"
#include "model/metrics_lanes_physical.inc"
