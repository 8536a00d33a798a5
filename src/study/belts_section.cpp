#include "study/belts_section.hpp"

#include <algorithm>
#include <string>
#include <string_view>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/belt_geometry.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

constexpr double kMostBeltTeeth = 100000;

// Stores a value that was read; false (out unchanged) when it failed to read.
bool assign(const std::optional<double>& read, double& out) {
  if (read) out = *read;
  return read.has_value();
}

bool read_lengths(const JsonField& v, BeltDrive& belt) {
  if (v.json().is_string() && v.json().get<std::string>() == "any") return true;
  constexpr std::string_view kRule =
      "must be \"any\" or a non-empty list of whole tooth counts from 1 to 100000";
  if (!v.json().is_array() || v.json().empty()) {
    v.value_problem(kRule);
    return false;
  }
  bool ok = true;
  for (const JsonField& item : v.elements()) {
    const auto teeth =
        item.whole_number(1, kMostBeltTeeth, "must be a whole number from 1 to 100000");
    if (teeth) belt.lengths_teeth.push_back(*teeth);
    ok = teeth.has_value() && ok;
  }
  std::sort(belt.lengths_teeth.begin(), belt.lengths_teeth.end());
  belt.lengths_teeth.erase(std::unique(belt.lengths_teeth.begin(), belt.lengths_teeth.end()),
                           belt.lengths_teeth.end());
  return ok;
}

std::optional<BeltDrive> read_belt(const JsonField& v) {
  if (!v.check_keys({"pitch_mm", "center_distance_in", "lengths_teeth", "tolerance_in"})) {
    return std::nullopt;
  }
  bool ok = true;
  BeltDrive belt;
  for (const std::string_view key : {"pitch_mm", "center_distance_in", "lengths_teeth"}) {
    if (!v.has(key)) {
      v.problem("needs \"" + std::string(key) + "\"");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  ok = assign(v.member("pitch_mm")->positive(), belt.pitch_mm);
  ok = assign(v.member("center_distance_in")->positive(), belt.center_distance_in) && ok;
  ok = read_lengths(*v.member("lengths_teeth"), belt) && ok;
  if (const auto t = v.member("tolerance_in"))
    ok = assign(t->non_negative(), belt.tolerance_in) && ok;
  if (!ok) return std::nullopt;
  return belt;
}

}  // namespace

std::optional<Belts> read_belts_section(const JsonField& section) {
  if (!section.check_keys({"front", "rear"})) return std::nullopt;
  if (!section.has("front") && !section.has("rear")) {
    section.problem("needs \"front\", \"rear\" or both");
    return std::nullopt;
  }
  Belts belts;
  bool ok = true;
  if (const auto f = section.member("front")) {
    belts.front = read_belt(*f);
    ok = belts.front.has_value();
  }
  if (const auto r = section.member("rear")) {
    belts.rear = read_belt(*r);
    ok = belts.rear.has_value() && ok;
  }
  if (!ok) return std::nullopt;
  return belts;
}

void check_belt_clearance(const JsonPlace& belt_place, const BeltDrive& belt,
                          double smallest_pulley_teeth, double smallest_motor_pulley_teeth) {
  const double pitch_in = belt.pitch_mm / units::kMillimetresPerInch;
  const double touching_in = pulley_pitch_radius(smallest_pulley_teeth, pitch_in) +
                             pulley_pitch_radius(smallest_motor_pulley_teeth, pitch_in);
  if (belt.center_distance_in > touching_in) return;
  belt_place.child("center_distance_in")
      .value_problem(format_value(belt.center_distance_in),
                     "must be > " + format_value(touching_in) +
                         " in, the sum of the pitch radii of the smallest pulleys (" +
                         format_value(smallest_pulley_teeth) + " and " +
                         format_value(smallest_motor_pulley_teeth) +
                         " teeth): closer, no pulley pair fits");
}

}  // namespace drivesweep
