#include "cli/lanes_switch.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string_view>
#include <vector>

#include "drivesweep/model/metrics_batch.hpp"

namespace drivesweep::cli {
namespace {

constexpr const char* kVariable = "DRIVESWEEP_LANES";

// "baseline, avx2, avx512": the kernels this CPU runs.
std::string supported_names() {
  std::string out;
  for (const LaneKernel k : supported_lane_kernels()) {
    if (!out.empty()) out += ", ";
    out += lane_kernel_name(k);
  }
  return out;
}

// The variable's value, when it is set and not empty.
std::optional<std::string_view> lanes_variable() {
  const char* value = std::getenv(kVariable);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string_view(value);
}

}  // namespace

bool apply_lanes_switch() {
  const std::optional<std::string_view> value = lanes_variable();
  if (!value) return true;
  const std::optional<LaneKernel> kernel = lane_kernel_named(*value);
  const std::vector<LaneKernel> supported = supported_lane_kernels();
  if (!kernel || std::find(supported.begin(), supported.end(), *kernel) == supported.end()) {
    std::cerr << "error: " << kVariable << "=" << *value << ": "
              << (kernel ? "this CPU cannot run it" : "not a kernel's name")
              << "; the kernels this CPU runs are " << supported_names() << "\n";
    return false;
  }
  use_lane_kernel(*kernel);
  return true;
}

std::string describe_lanes() {
  const std::string in_use(lane_kernel_name(lane_kernel_in_use()));
  if (lanes_variable()) {
    return in_use + " (" + kVariable + "; this CPU has " + supported_names() + ")";
  }
  return in_use + " (the fastest of " + supported_names() + " on this CPU)";
}

}  // namespace drivesweep::cli
