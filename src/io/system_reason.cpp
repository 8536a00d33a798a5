#include "drivesweep/io/system_reason.hpp"

#include <cerrno>

namespace drivesweep {

std::string system_reason(int errno_value) {
  if (errno_value == ENOENT) return "no such file";
  std::string s = std::generic_category().message(errno_value);
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = static_cast<char>(s[0] - 'A' + 'a');
  return s;
}

std::string system_reason(const std::error_code& ec) { return system_reason(ec.value()); }

}  // namespace drivesweep
