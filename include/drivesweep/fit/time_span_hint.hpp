#pragma once
// A hint for a log whose time span no sprint has: thousands of "seconds" are milliseconds
// labelled time_s, a few thousandths of a second are seconds labelled time_ms.

#include <optional>
#include <string>

#include "drivesweep/fit/fit_log.hpp"

namespace drivesweep {

// What a logged sprint plausibly spans, s: a launch alone up to a long run with rest around it.
inline constexpr double kShortestSprintLogS = 0.25;
inline constexpr double kLongestSprintLogS = 120.0;

// The hint for `log`, or nullopt when its span (first to last sample) is plausible.
[[nodiscard]] std::optional<std::string> time_span_hint(const FitLog& log);

}  // namespace drivesweep
