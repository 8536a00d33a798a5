#pragma once
// How a design's motion is computed: by which drive model, and with the exact piecewise solution
// or the spec's Euler loop.

#include <optional>
#include <string_view>

#include "drivesweep/model/drive_model.hpp"

namespace drivesweep {

enum class Method { exact, euler };

struct Match;  // match.hpp

[[nodiscard]] std::string_view to_string(Method m) noexcept;
[[nodiscard]] std::optional<Method> parse_method(std::string_view s) noexcept;

struct SimulationSettings {
  Method method = Method::exact;
  double time_step_s = 0.02;            // dt of the Euler loop (template value, spec Table 5)
  double total_time_s = 5.0;            // t_end
  DriveModel model = DriveModel::spec;  // the study's top-level "model"
  // The physical model's match-model metrics (metrics_match.hpp) are computed only when set: a
  // study that names none of them, and gives none of their inputs, pays nothing for them.
  bool match_model_metrics = false;
  const Match* match = nullptr;  // the study's "match" (Study::match owns it); none without one
};

}  // namespace drivesweep
