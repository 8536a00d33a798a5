#pragma once
// The operating system's reason for a failed file operation, worded as drivesweep's other
// messages are: lower case ("permission denied"), and "no such file" for ENOENT.

#include <string>
#include <system_error>

namespace drivesweep {

[[nodiscard]] std::string system_reason(int errno_value);
[[nodiscard]] std::string system_reason(const std::error_code& ec);

}  // namespace drivesweep
