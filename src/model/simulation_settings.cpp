#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

std::string_view to_string(Method m) noexcept { return m == Method::exact ? "exact" : "euler"; }

std::optional<Method> parse_method(std::string_view s) noexcept {
  if (s == "exact") return Method::exact;
  if (s == "euler") return Method::euler;
  return std::nullopt;
}

}  // namespace drivesweep
