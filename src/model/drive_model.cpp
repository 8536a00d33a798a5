#include "drivesweep/model/drive_model.hpp"

namespace drivesweep {

std::string_view to_string(DriveModel m) noexcept {
  return m == DriveModel::spec ? "spec" : "physical";
}

std::optional<DriveModel> parse_drive_model(std::string_view s) noexcept {
  if (s == "spec") return DriveModel::spec;
  if (s == "physical") return DriveModel::physical;
  return std::nullopt;
}

}  // namespace drivesweep
