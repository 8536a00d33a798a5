#pragma once
// Reads a study's "parts": an inline object, or the name of a parts file relative to the study.

#include <optional>

#include "drivesweep/io/json_field.hpp"
#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/study/part_catalog.hpp"

namespace drivesweep {

// The catalog `v` gives, or nullopt after reporting its problems to `diagnostics` (a parts
// file's at their place in that file; one it cannot read at `v`). `study_path` locates a parts
// file; `document` receives the file's JSON, which the study's hash covers.
[[nodiscard]] std::optional<PartCatalog> read_parts(const JsonField& v,
                                                    const std::string& study_path, DriveModel model,
                                                    Diagnostics& diagnostics,
                                                    std::optional<nlohmann::json>& document);

}  // namespace drivesweep
