#include "drivesweep/io/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace drivesweep {

std::string format_value(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, result.ptr);
}

std::string format_at_step(double x, double step) {
  if (!std::isfinite(x) || !std::isfinite(step)) return format_value(x);
  char buf[400];
  // The step's decimals: its shortest round-trip form written without an exponent.
  auto result = std::to_chars(buf, buf + sizeof buf, step, std::chars_format::fixed);
  const std::string_view step_text(buf, static_cast<std::size_t>(result.ptr - buf));
  const std::size_t point = step_text.find('.');
  const int decimals =
      point == std::string_view::npos ? 0 : static_cast<int>(step_text.size() - point - 1);
  result = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, decimals);
  std::string text(buf, result.ptr);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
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

std::string format_count(double n, std::string_view noun) {
  return format_value(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

}  // namespace drivesweep
