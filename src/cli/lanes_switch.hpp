#pragma once
// DRIVESWEEP_LANES: the instruction set of the batch kernel for the whole run (baseline, avx2 or
// avx512), and how the program names the one in use.

#include <string>

namespace drivesweep::cli {

// Makes the batch run the kernel DRIVESWEEP_LANES names, when it is set and not empty. A name
// that is not a kernel's, or one this CPU cannot run: prints one line naming the kernels it
// supports and returns false (exit 2).
[[nodiscard]] bool apply_lanes_switch();

// "avx512 (the fastest of baseline, avx2, avx512 on this CPU)", or "avx2 (DRIVESWEEP_LANES; this
// CPU has baseline, avx2, avx512)" when the variable chose it.
[[nodiscard]] std::string describe_lanes();

}  // namespace drivesweep::cli
