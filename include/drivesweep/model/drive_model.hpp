#pragma once
// Which drive model turns a design into motion: the spec's lumped motor line (eqs. 65-67, 74-75)
// or the physical motor, ESC and battery model of docs/physical-model.md. A study or design file
// selects it with the top-level key "model".

#include <optional>
#include <string_view>

namespace drivesweep {

// Enumerators equal their JSON strings.
enum class DriveModel { spec, physical };

[[nodiscard]] std::string_view to_string(DriveModel m) noexcept;
[[nodiscard]] std::optional<DriveModel> parse_drive_model(std::string_view s) noexcept;

}  // namespace drivesweep
