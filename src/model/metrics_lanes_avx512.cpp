// The batch kernel built for AVX-512 F, DQ, BW, VL and CD (CMakeLists.txt sets the flags).
#define DRIVESWEEP_LANE_KERNEL kernel_avx512
#include "model/metrics_lanes_kernel.inc"
