#pragma once
// JSON laid out for a person to edit: one member per line, but an array or an object of
// scalars that fits on a line stays on it ({"from": 16, "to": 24}, [2, 2.5, 3]).

#include <string>

#include <nlohmann/json.hpp>

namespace drivesweep {

// The document with a two-space indent and a final newline; whole numbers without ".0".
[[nodiscard]] std::string readable_json(const nlohmann::ordered_json& j);

}  // namespace drivesweep
