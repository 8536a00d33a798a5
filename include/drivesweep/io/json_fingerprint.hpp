#pragma once
// A stable fingerprint of a JSON value (results.json's "study_hash"): FNV-1a with the 64-bit
// prime, of the value's compact text, exactly the bytes nlohmann's dump() gives (keys in sorted
// order, no spaces). Its offset basis is 1469598103934665603, the published one without its last
// digit, as drivesweep has always used: earlier results keep their hashes. Computed with an
// explicit stack instead of recursion, so that no depth of nesting can exhaust the call stack.

#include <cstdint>

#include <nlohmann/json.hpp>

namespace drivesweep {

[[nodiscard]] std::uint64_t json_fingerprint(const nlohmann::json& value);

}  // namespace drivesweep
