#pragma once
// What to tell a user who wrote a parameter or metric name that is not one: the closest name in
// either table (a metric where a parameter belongs is named as a metric), and the command that
// lists the names.

#include <string>
#include <string_view>

namespace drivesweep {

enum class NameKind { parameter, metric };

// For a `word` that is not a name of kind `wanted`, the text after "unknown parameter" or
// "not a metric": '; did you mean "front_pulley_teeth"? (see drivesweep list parameters)',
// '; "top_speed_mph" is a metric, not a parameter (see drivesweep list parameters)',
// '; did you mean the metric "top_speed_mph"? (see drivesweep list parameters)', or
// '; see drivesweep list parameters' when no name is close.
[[nodiscard]] std::string unknown_name_hint(std::string_view word, NameKind wanted);

}  // namespace drivesweep
