#include "drivesweep/study/starting_study.hpp"

#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// A parameter required without a default: the example value written, and why it is that value.
struct RequiredExample {
  std::string_view name;
  double value;
  std::string_view note;
};
constexpr std::array kRequiredExamples{
    RequiredExample{"motor_resistance_ohm", 0.035,
                    "an assumed value, a 1400 rpm/V outrunner of the 3536 size: measure yours"},
};

// The swept parameters and how far either side of the default they go: the driven pulleys by
// whole teeth (a bare interval on a tooth count is every whole number in it), the wheels in
// half inches (the ride-height rule pairs each front wheel with one rear wheel).
constexpr double kFrontPulleySpanTeeth = 4;
constexpr double kRearPulleySpanTeeth = 6;
constexpr double kWheelStepIn = 0.5;

// The objective's distance, the spec author's question.
constexpr double kDistanceFt = 16;
constexpr double kRideHeightOffsetIn = 0.5;
constexpr double kMaxMismatchPercent = 0.5;
// Stock parts come in steps, so their wheels sync less closely.
constexpr double kPartsMaxMismatchPercent = 2;
// The weight budget of a study with parts: the default robot's weight, of which this much is
// left for the parts the study chooses (two of each, one per side).
constexpr double kPartsAllowanceLb = 3.5;

double default_of(std::string_view name) { return *default_value(*find_parameter(name)); }

// The values of a swept wheel: the default and one step either side.
ordered_json wheel_values(std::string_view name) {
  const double d = default_of(name);
  return ordered_json::array({d - kWheelStepIn, d, d + kWheelStepIn});
}

ordered_json teeth_interval(std::string_view name, double span) {
  const double d = default_of(name);
  return {{"from", d - span}, {"to", d + span}};
}

// Parameters a parts file sets in a study with parts.
bool set_by_parts(std::string_view name) {
  return name == "gearbox_reduction" || name == "motor_kv_rpm_per_volt" ||
         name == "front_motor_pulley_teeth" || name == "rear_motor_pulley_teeth" ||
         name == "front_pulley_teeth" || name == "rear_pulley_teeth" ||
         name == "front_wheel_diameter_in" || name == "rear_wheel_diameter_in" ||
         name == "total_weight_lb";
}

// "- front_wheel_diameter_in (in), default 2.5: Front wheel diameter, 2 r_fw; swept"
std::string parameter_line(const ParameterInfo& p, const std::optional<double>& value,
                           std::string_view how) {
  std::string s =
      "- " + std::string(p.name) + (p.unit.empty() ? "" : " (" + std::string(p.unit) + ")");
  if (value) {
    s += ", default " + format_value(*value);
  } else {
    s += ", optional, not set";
  }
  s += ": " + std::string(p.description);
  if (!how.empty()) s += "; " + std::string(how);
  return s;
}

std::string_view how_written(const ParameterInfo& p, const StartingStudyOptions& o) {
  for (const RequiredExample& e : kRequiredExamples) {
    if (e.name == p.name) return e.note;
  }
  const std::string_view n = p.name;
  if (o.parts_file && set_by_parts(n)) {
    return n == "total_weight_lb" ? "here the weight budget's base plus the chosen parts"
                                  : "here set by the parts file";
  }
  if (n == "front_pulley_teeth" || n == "rear_pulley_teeth" || n == "front_wheel_diameter_in" ||
      n == "rear_wheel_diameter_in") {
    return "swept here";
  }
  return "";
}

std::string description(const StartingStudyOptions& o) {
  std::string s =
      "A starting study for your own robot, written by drivesweep init: replace the values with "
      "your robot's, then check it with drivesweep validate and rank its designs with drivesweep "
      "run. Every parameter is at its default (the spec's 30 lb robot, one motor per side "
      "driving a front and a rear wheel through a gearbox and two timing belts). The study ";
  s += o.parts_file ? "chooses among the parts of " + *o.parts_file +
                          " (examples: replace them with the parts you can buy) under a weight "
                          "budget"
                    : "sweeps the driven pulleys and the wheels around their defaults";
  s += ", keeps the robot level (the rear axle mount sits " + format_value(kRideHeightOffsetIn) +
       " in higher) with its front and rear wheels at the same speed and able to break "
       "traction when pushing, and ranks the designs by their time to " +
       format_value(kDistanceFt) + " ft. ";
  if (o.model == DriveModel::physical) {
    s += "The physical model computes the motor, ESC and pack from their own parameters. ";
  }
  s += "drivesweep list parameters gives every parameter's allowed and plausible values.\n"
       "The parameters (name, unit, default: what it is):";
  for (const ParameterInfo& p : parameter_table()) {
    if (!uses(o.model, p)) continue;
    s += "\n" + parameter_line(p, starting_value(p), how_written(p, o));
  }
  return s;
}

ordered_json parameters(const StartingStudyOptions& o) {
  ordered_json out = ordered_json::object();
  if (o.parts_file) {
    for (const char* kind : {"gearbox", "motor", "motor_pulleys", "front_pulley", "rear_pulley",
                             "front_wheel", "rear_wheel"}) {
      out[kind] = "all";
    }
  }
  for (const ParameterInfo& p : parameter_table()) {
    if (!uses(o.model, p)) continue;
    const std::string name(p.name);
    if (o.parts_file && set_by_parts(name)) continue;
    if (name == "front_pulley_teeth") {
      out[name] = teeth_interval(name, kFrontPulleySpanTeeth);
    } else if (name == "rear_pulley_teeth") {
      out[name] = teeth_interval(name, kRearPulleySpanTeeth);
    } else if (name == "front_wheel_diameter_in" || name == "rear_wheel_diameter_in") {
      out[name] = wheel_values(name);
    } else if (const auto value = starting_value(p)) {
      out[name] = *value;
    }
  }
  return out;
}

// The grid's default design, to be replaced by one's current robot.
ordered_json baseline() {
  ordered_json out = ordered_json::object();
  for (const char* name : {"front_wheel_diameter_in", "front_pulley_teeth",
                           "rear_wheel_diameter_in", "rear_pulley_teeth"}) {
    out[name] = default_of(name);
  }
  return out;
}

ordered_json constraints(const StartingStudyOptions& o) {
  ordered_json c{
      {"ride_height",
       {{"rear_radius_minus_front_radius_in", kRideHeightOffsetIn}, {"tolerance_in", 0.0}}},
      {"wheel_speed_match",
       {{"max_mismatch_percent", o.parts_file ? kPartsMaxMismatchPercent : kMaxMismatchPercent}}}};
  if (o.parts_file) {
    const double max_lb = default_of("total_weight_lb");
    c["weight"] = {{"base_lb", max_lb - kPartsAllowanceLb}, {"max_lb", max_lb}};
  }
  c["limits"] = ordered_json::array({{{"metric", "traction_ratio"}, {"min", 1.0}}});
  return c;
}

// One example part: its name, parameters and mass.
ordered_json part(const std::string& name, ordered_json values, double mass_g) {
  return {{"name", name},
          {"parameters", std::move(values)},
          {"mass_g", std::round(mass_g)},
          {"source", "an example part: replace it with one you can buy"},
          {"notes",
           "Example values around drivesweep's defaults; the mass is a guess: weigh "
           "yours."}};
}

// Driven pulleys of `name` from the default less `span` teeth to it plus `span`, every second
// tooth count, about 1.2 g a tooth.
ordered_json pulleys(std::string_view name, double span) {
  ordered_json out = ordered_json::array();
  const double d = default_of(name);
  for (double teeth = d - span; teeth <= d + span; teeth += 2) {
    out.push_back(
        part("HTD5 " + format_value(teeth) + "T", {{std::string(name), teeth}}, 1.2 * teeth));
  }
  return out;
}

// Wheels of `name` a half inch either side of the default, about 10 g per square inch of
// diameter.
ordered_json wheels(std::string_view name) {
  ordered_json out = ordered_json::array();
  for (const ordered_json& v : wheel_values(name)) {
    const double d = v.get<double>();
    out.push_back(part(format_value(d) + " in wheel", {{std::string(name), d}}, 10 * d * d));
  }
  return out;
}

}  // namespace

std::optional<double> starting_value(const ParameterInfo& p) noexcept {
  for (const RequiredExample& e : kRequiredExamples) {
    if (e.name == p.name) return e.value;
  }
  return default_value(p);
}

ordered_json starting_study(const StartingStudyOptions& o) {
  ordered_json j;
  j["name"] = o.name;
  j["description"] = description(o);
  if (o.model != DriveModel::spec) j["model"] = std::string(to_string(o.model));
  if (o.parts_file) j["parts"] = *o.parts_file;
  j["parameters"] = parameters(o);
  j["simulation"] = {{"method", "exact"}, {"time_step_s", 0.02}, {"total_time_s", 5.0}};
  j["constraints"] = constraints(o);
  j["objective"] = {{"minimize", "time_to_distance_s"}, {"distance_ft", kDistanceFt}};
  // A baseline of parameter values is no choice of parts: only without a parts file.
  if (!o.parts_file) j["baseline"] = baseline();
  j["search"] = {{"method", "grid"}};
  j["output"] = {{"top", 10}};
  return j;
}

ordered_json starting_parts() {
  const double reduction = default_of("gearbox_reduction");
  const double kv = default_of("motor_kv_rpm_per_volt");
  const double motor_teeth = default_of("front_motor_pulley_teeth");
  return {{"gearbox", ordered_json::array({part(format_value(reduction) + ":1 gearbox",
                                                {{"gearbox_reduction", reduction}}, 250)})},
          {"motor", ordered_json::array({part(format_value(kv) + " rpm/V motor",
                                              {{"motor_kv_rpm_per_volt", kv}}, 200)})},
          {"motor_pulleys",
           ordered_json::array({part("HTD5 " + format_value(motor_teeth) + "T pulley pair",
                                     {{"front_motor_pulley_teeth", motor_teeth},
                                      {"rear_motor_pulley_teeth", motor_teeth}},
                                     2 * 1.2 * motor_teeth)})},
          {"front_pulley", pulleys("front_pulley_teeth", kFrontPulleySpanTeeth)},
          {"rear_pulley", pulleys("rear_pulley_teeth", kRearPulleySpanTeeth)},
          {"front_wheel", wheels("front_wheel_diameter_in")},
          {"rear_wheel", wheels("rear_wheel_diameter_in")}};
}

}  // namespace drivesweep
