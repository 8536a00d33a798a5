#pragma once
// Studies written once: a study file is generated from the insides of its sections, and the
// sections that several tests share are named here.

#include <optional>
#include <string>
#include <string_view>

#include "drivesweep/study/study.hpp"

namespace drivesweep::test {

// The shipped sweep's question (studies/shear-force-sweep.json): level to 0.5 in, wheel speeds
// within 0.5 %, able to break traction; the fastest to 16 ft, simulated exactly for 5 s.
inline constexpr std::string_view kShearForceConstraints = R"(
    "ride_height": {"rear_radius_minus_front_radius_in": 0.5, "tolerance_in": 0.0},
    "wheel_speed_match": {"max_mismatch_percent": 0.5},
    "limits": [{"metric": "traction_ratio", "min": 1.0}])";
inline constexpr std::string_view kFastestTo16Ft =
    R"("minimize": "time_to_distance_s", "distance_ft": 16)";
inline constexpr std::string_view kExact5s =
    R"("method": "exact", "time_step_s": 0.02, "total_time_s": 5)";

// A study file from what goes between the braces of each section; a section left empty is
// left out of the file, and `top` sets "output": {"top": n}.
struct StudyText {
  std::string name{};
  std::string model{};  // the top-level "model" ("physical"); left out when empty
  std::string parameters{};
  std::string simulation{};
  std::string constraints{};
  std::string objective{};
  std::string search{};
  std::string report{};
  std::optional<int> top{};

  [[nodiscard]] std::string json() const;
};

// The shipped sweep's question (its simulation, constraints and objective) over `parameters`.
[[nodiscard]] StudyText shear_force_question(std::string name, std::string parameters);

// The study in `text`, loaded as if read from the file `file`.
[[nodiscard]] Study study_from(std::string_view text, const std::string& file = "s.json");
[[nodiscard]] Study study_from(const StudyText& study, const std::string& file = "s.json");

}  // namespace drivesweep::test
