#include "drivesweep/io/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace drivesweep {

std::string format_value(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, result.ptr);
}

std::string format_significant(double x, int digits) {
  if (!std::isfinite(x)) return format_value(x);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string format_cell(double x, int digits) {
  return std::isfinite(x) ? format_significant(x, digits) : std::string("-");
}

}  // namespace drivesweep
