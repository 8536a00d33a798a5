#include "study/match_section.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/match.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

using Kind = MatchSegment::Kind;

// A segment's one key: its kind and how its amount converts to the model's unit.
struct SegmentKey {
  std::string_view key;
  Kind kind;
  double to_model_unit;  // metres, seconds or radians per the key's unit
};
constexpr SegmentKey kSegmentKeys[] = {{"sprint_ft", Kind::sprint, units::kMetresPerFoot},
                                       {"sprint_m", Kind::sprint, 1.0},
                                       {"push_s", Kind::push, 1.0},
                                       {"turn_deg", Kind::turn, units::kPi / 180.0},
                                       {"rest_s", Kind::rest, 1.0}};
constexpr std::string_view kSegmentRule =
    "must have exactly one key: sprint_ft, sprint_m, push_s, turn_deg or rest_s (one segment "
    "per object)";

// Whether the file gives the parameter, valid or not: in /parameters, or set by a part axis.
bool file_gives(const JsonField& root, const Study& study, std::string_view name) {
  const ParameterInfo* p = find_parameter(name);
  if (p != nullptr && study.axis(p) != nullptr) return true;
  const auto parameters = root.member("parameters");
  return parameters && parameters->has(name);
}

std::optional<MatchSegment> read_segment(const JsonField& v) {
  if (!v.json().is_object()) {
    v.value_problem(kSegmentRule);
    return std::nullopt;
  }
  std::vector<std::string_view> allowed;
  for (const SegmentKey& k : kSegmentKeys) allowed.push_back(k.key);
  (void)v.check_keys(allowed);  // an unknown key has its own line
  const SegmentKey* found = nullptr;
  std::size_t known = 0;
  for (const SegmentKey& k : kSegmentKeys) {
    if (v.has(k.key)) {
      found = &k;
      ++known;
    }
  }
  if (known != 1) {
    if (known > 1 || v.json().empty()) v.value_problem(kSegmentRule);
    return std::nullopt;
  }
  const auto amount = v.member(found->key)->positive();
  if (!amount) return std::nullopt;
  return MatchSegment{found->kind, *amount * found->to_model_unit};
}

std::optional<Match> read_match(const JsonField& v) {
  if (!v.check_keys({"duration_s", "cycle"})) return std::nullopt;
  const auto duration = v.member("duration_s");
  const auto cycle = v.member("cycle");
  if (!duration || !cycle) {
    // A misspelt key has its own line already.
    const std::size_t known = (duration ? 1u : 0u) + (cycle ? 1u : 0u);
    if (v.members().size() > known) return std::nullopt;
    v.problem(std::string("needs \"") + (duration ? "cycle" : "duration_s") +
              "\": a match is {\"duration_s\": 150, \"cycle\": [{\"sprint_ft\": 16}, "
              "{\"push_s\": 3}, {\"turn_deg\": 180}, {\"rest_s\": 2}]}");
    return std::nullopt;
  }
  Match match;
  bool ok = true;
  if (const auto d = duration->positive()) {
    match.duration_s = *d;
  } else {
    ok = false;
  }
  if (!cycle->json().is_array() || cycle->json().empty()) {
    cycle->value_problem(
        "must be a non-empty list of segments, each {\"sprint_ft\"|\"sprint_m\"|\"push_s\"|"
        "\"turn_deg\"|\"rest_s\": amount}");
    return std::nullopt;
  }
  for (const JsonField& item : cycle->elements()) {
    if (auto segment = read_segment(item)) {
      match.cycle.push_back(*segment);
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return match;
}

// The needs of a match in a physical study: the thermal network, and a turn's footprint.
void check_match_needs(const JsonField& root, const JsonField& v, const Study& study) {
  const JsonPlace parameters = root.place().child("parameters");
  for (std::string_view name : kThermalNetworkParameters) {
    if (file_gives(root, study, name)) continue;
    parameters.child(name).problem(
        "missing; a \"match\" needs the motor's thermal network: motor_winding_to_case_k_per_w, "
        "motor_case_to_ambient_k_per_w, motor_heat_capacity_j_per_k and "
        "motor_case_heat_capacity_j_per_k (each > 0)");
  }
  const auto cycle = v.member("cycle");
  if (!cycle) return;
  const std::vector<JsonField> segments = cycle->elements();
  const auto turn = std::ranges::find_if(
      segments, [](const JsonField& s) { return s.json().is_object() && s.has("turn_deg"); });
  if (turn == segments.end()) return;
  std::vector<std::string> missing;
  for (const char* name : {"wheelbase_in", "track_width_in"}) {
    if (!file_gives(root, study, name)) missing.push_back(std::string("/parameters/") + name);
  }
  if (missing.empty()) return;
  turn->value_problem(
      "a pivot turn needs wheelbase_in and track_width_in (the wheels' "
      "footprint): " +
      (missing.size() == 2 ? missing[0] + " and " + missing[1] + " are missing"
                           : missing[0] + " is missing"));
}

// The values a parameter takes over the study's designs: its axis's (a link's from the end of
// its chain; an interval's ends), or its base value; none for a chain that does not end.
std::vector<double> values_over_designs(const Study& study, std::string_view name) {
  const ParameterInfo* p = find_parameter(name);
  const ParameterAxis* a = study.axis(p);
  for (std::size_t hops = 0; a != nullptr && a->same_as != nullptr; ++hops) {
    if (hops > parameter_table().size()) return {};
    p = a->same_as;
    a = study.axis(p);
  }
  if (a == nullptr) return {study.base.*p->member};
  return a->continuous ? std::vector<double>{a->from, a->to} : a->values;
}

// motor_max_winding_temperature_c above ambient_temperature_c in every design: the smallest
// limit against the highest ambient.
void check_winding_limit_above_ambient(const JsonField& root, const Study& study) {
  const ParameterInfo* limit = find_parameter("motor_max_winding_temperature_c");
  if (study.axis(limit) == nullptr && is_not_given(*limit, study.base.*limit->member)) return;
  const std::vector<double> limits = values_over_designs(study, limit->name);
  const std::vector<double> ambients = values_over_designs(study, "ambient_temperature_c");
  if (limits.empty() || ambients.empty()) return;
  const double lowest = *std::ranges::min_element(limits);
  const double highest = *std::ranges::max_element(ambients);
  if (lowest > highest) return;
  const bool one_design = limits.size() == 1 && ambients.size() == 1;
  root.place()
      .child("parameters")
      .child(limit->name)
      .value_problem(format_value(lowest), "must be > ambient_temperature_c (" +
                                               format_value(highest) + " C)" +
                                               (one_design ? "" : " in every design"));
}

}  // namespace

MatchModelInputs given_match_model_inputs(const JsonField& root, const Study& study) {
  MatchModelInputs in = match_model_inputs(study);
  in.match = root.has("match");
  in.missing_thermal = {};
  for (std::string_view name : kThermalNetworkParameters) {
    if (!file_gives(root, study, name)) {
      in.missing_thermal = name;
      break;
    }
  }
  in.winding_limit = file_gives(root, study, "motor_max_winding_temperature_c");
  in.battery_capacity = file_gives(root, study, "battery_capacity_mah");
  in.footprint =
      file_gives(root, study, "wheelbase_in") && file_gives(root, study, "track_width_in");
  return in;
}

void read_match_section(const JsonField& root, bool model_known, Study& study) {
  const bool physical = study.simulation.model == DriveModel::physical;
  if (const auto v = root.member("match")) {
    if (model_known && !physical) {
      v->problem("needs \"model\": \"physical\" (the spec model has no match)");
    } else if (auto match = read_match(*v)) {
      if (physical) check_match_needs(root, *v, study);
      study.match = std::make_shared<const Match>(std::move(*match));
      study.simulation.match = study.match.get();
    }
  }
  if (physical) check_winding_limit_above_ambient(root, study);
  study.simulation.match_model_metrics =
      wants_match_model_metrics(study, match_model_inputs(study));
}

}  // namespace drivesweep
