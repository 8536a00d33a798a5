#pragma once
// A part axis (docs/parts-and-belts.md): /parameters/KIND names parts of that kind (one name, a
// list of names, or "all"), and becomes one axis per parameter the kind sets, zipped together.

#include <optional>
#include <vector>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/study/part_catalog.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {

// The axes `v` chooses from `kind` (the leader first), or nullopt after reporting its problems:
// an unknown name (with a did-you-mean hint), a name given twice, an empty list.
[[nodiscard]] std::optional<std::vector<ParameterAxis>> read_part_axis(const PartKind& kind,
                                                                       const JsonField& v);

}  // namespace drivesweep
