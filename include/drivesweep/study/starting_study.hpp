#pragma once
// The study `drivesweep init` writes: a starting point for one's own robot, valid as written.
// Every parameter of the model is at its default (the parameter table's), named with its unit
// and description in the study's "description"; the front and rear driven pulleys and wheels
// are swept around their defaults; the robot is kept level (ride height) with its wheels synced
// (wheel-speed match) and able to break traction; the objective is the time to 16 ft. With a
// parts file, the gearbox, motor, pulleys and wheels are example parts instead, under a weight
// budget.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/model/drive_model.hpp"
#include "drivesweep/model/parameters.hpp"

namespace drivesweep {

struct StartingStudyOptions {
  std::string name;                       // the study's "name"
  DriveModel model = DriveModel::spec;    // its "model"
  std::optional<std::string> parts_file;  // set: the study's "parts", relative to the study
};

// The value init writes for a parameter the model uses: its default, or for a parameter
// required without one (motor_resistance_ohm) an example to be replaced by a measurement;
// nullopt for an optional parameter that is then left out (p, q, B, C_th).
[[nodiscard]] std::optional<double> starting_value(const ParameterInfo& p) noexcept;

[[nodiscard]] nlohmann::ordered_json starting_study(const StartingStudyOptions& o);

// The parts file of a study with parts: example gearbox, motor, motor pulleys, driven pulleys
// and wheels around the defaults, each marked as an example to be replaced.
[[nodiscard]] nlohmann::ordered_json starting_parts();

}  // namespace drivesweep
