#include "drivesweep/study/study_schema.hpp"

#include <string>
#include <string_view>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/nlopt_algorithms.hpp"
#include "drivesweep/study/search_options.hpp"
#include "drivesweep/study/study.hpp"

namespace drivesweep {
namespace {

using Json = nlohmann::ordered_json;

// An object with exactly these properties (a typo is an error, as in the loader).
Json strict_object(Json properties, const char* description = nullptr) {
  Json o{{"type", "object"}};
  if (description != nullptr) o["description"] = description;
  o["properties"] = std::move(properties);
  o["additionalProperties"] = false;
  return o;
}

Json number_above(double lowest) { return Json{{"type", "number"}, {"exclusiveMinimum", lowest}}; }
Json number_from(double lowest) { return Json{{"type", "number"}, {"minimum", lowest}}; }
Json whole_number(double lowest, double highest, const char* description = nullptr) {
  Json n{{"type", "integer"}, {"minimum", lowest}, {"maximum", highest}};
  if (description != nullptr) n["description"] = description;
  return n;
}

Json metric_names() {
  Json names = Json::array();
  for (const MetricInfo& m : metric_table()) names.push_back(m.name);
  return Json{{"enum", std::move(names)}};
}

Json parameter_names() {
  Json names = Json::array();
  for (const ParameterInfo& p : parameter_table()) names.push_back(p.name);
  return Json{{"enum", std::move(names)}};
}

// One value of the parameter: its rule and hard bounds (parameter_rule_violation).
Json parameter_number(const ParameterInfo& p) {
  Json n{{"type", p.is_integer ? "integer" : "number"}};
  if (p.rule == ParameterRule::non_negative || p.rule == ParameterRule::within_hard) {
    n["minimum"] = p.hard.min;
  } else {  // > 0, and at least the hard bound
    n["exclusiveMinimum"] = 0;
    n["minimum"] = p.hard.min;
  }
  n["maximum"] = p.hard.max;
  return n;
}

// A discrete set of the parameter's values (axis_reader.hpp): a number, a list, a range or a
// linspace.
Json discrete_values(const ParameterInfo& p) {
  const Json number{{"$ref", "#/definitions/" + std::string(p.name)}};
  const Json step = p.is_integer ? whole_number(1, p.hard.max) : number_above(0);
  Json any = Json::array();
  any.push_back(number);
  any.push_back(Json{{"type", "array"}, {"minItems", 1}, {"uniqueItems", true}, {"items", number}});
  any.push_back(strict_object({{"from", number}, {"to", number}, {"step", step}}));
  any.back()["required"] = {"from", "to", "step"};
  any.push_back(strict_object({{"from", number}, {"to", number}, {"count", whole_number(1, 1e7)}}));
  any.back()["required"] = {"from", "to", "count"};
  return any;
}

// The grammar of a parameter's values (axis_reader.hpp): a number, a list, a range, a linspace,
// a bare interval or a same_as link.
Json parameter_values(const ParameterInfo& p) {
  const Json number{{"$ref", "#/definitions/" + std::string(p.name)}};
  std::string description(p.description);
  description += " (" + (p.unit.empty() ? std::string("no unit") : std::string(p.unit)) +
                 "; allowed " + describe_rule(p) + ", plausible " + describe_plausible_range(p);
  const auto d = default_value(p);
  description += d ? "; default " + format_value(*d) + ")" : "; not set by default)";
  Json any = discrete_values(p);
  any.push_back(strict_object({{"from", number}, {"to", number}}));
  any.back()["required"] = {"from", "to"};
  any.push_back(strict_object({{"same_as", parameter_names()}}));
  any.back()["required"] = {"same_as"};
  return Json{{"description", std::move(description)}, {"anyOf", std::move(any)}};
}

Json parameters_section() {
  Json properties = Json::object();
  for (const ParameterInfo& p : parameter_table()) properties[p.name] = parameter_values(p);
  Json section = strict_object(std::move(properties),
                               "Design parameters: a value, a list, a range {from, to, step}, a "
                               "linspace {from, to, count}, an interval {from, to} or {same_as: "
                               "NAME}; those left out take the spec's Table 5 values (drivesweep "
                               "list parameters). A key that names a part kind takes a part name, "
                               "a list of names or \"all\"");
  const Json name{{"type", "string"}};
  section["additionalProperties"] = {
      {"oneOf",
       {name, {{"type", "array"}, {"minItems", 1}, {"uniqueItems", true}, {"items", name}}}}};
  return section;
}

// How many of a part the robot carries; without it a part of a side counts twice.
Json per_robot_count() {
  return whole_number(1, kMostPerRobot,
                      "How many of the part the robot carries (not for a motor); without it a "
                      "part counts twice, one a side");
}

// The parts a study chooses from: a parts file relative to the study, or the kinds inline.
Json parts_section() {
  Json values = Json::object();
  for (const ParameterInfo& p : parameter_table()) {
    values[p.name] = {{"$ref", "#/definitions/" + std::string(p.name)}};
  }
  Json parameters = strict_object(std::move(values), "The parameters the part sets");
  parameters["minProperties"] = 1;
  Json part = strict_object({{"name", {{"type", "string"}}},
                             {"parameters", std::move(parameters)},
                             {"mass_g", number_from(0)},
                             {"per_robot", per_robot_count()},
                             {"source", {{"type", "string"}}},
                             {"notes", {{"type", "string"}}}});
  part["required"] = {"name", "parameters"};
  Json kinds{{"type", "object"},
             {"additionalProperties", {{"type", "array"}, {"minItems", 1}, {"items", part}}}};
  return {{"description",
           "Part kinds (motor, gearbox, ...), each a list of named parts; or a parts file "
           "holding them, relative to the study"},
          {"oneOf", {{{"type", "string"}}, std::move(kinds)}}};
}

// One design: a single value of each parameter it names, or a design file.
Json baseline_section() {
  Json properties = Json::object();
  for (const ParameterInfo& p : parameter_table()) {
    properties[p.name] = {{"$ref", "#/definitions/" + std::string(p.name)}};
  }
  Json design_file{{"type", "string"},
                   {"description",
                    "A design file (a study whose parameters are all single "
                    "values, as simulate reads), relative to the study"}};
  return {{"description",
           "The current design, ranked among the feasible ones and compared with the pick: "
           "parameter values over the study's fixed ones, or a design file"},
          {"oneOf", {strict_object(std::move(properties)), std::move(design_file)}}};
}

Json simulation_section() {
  return strict_object({{"method", {{"enum", {"exact", "euler"}}}},
                        {"time_step_s", number_above(0)},
                        {"total_time_s", number_above(0)}});
}

Json constraints_section() {
  Json ride_height = strict_object({{"rear_radius_minus_front_radius_in", {{"type", "number"}}},
                                    {"tolerance_in", number_from(0)}});
  ride_height["required"] = {"rear_radius_minus_front_radius_in"};
  Json by_percent = strict_object({{"max_mismatch_percent", number_from(0)}});
  by_percent["required"] = {"max_mismatch_percent"};
  Json by_difference = strict_object({{"max_k_sys_difference_m_per_rad", number_from(0)}});
  by_difference["required"] = {"max_k_sys_difference_m_per_rad"};
  Json limit = strict_object(
      {{"metric", metric_names()},
       {"min", {{"type", "number"}}},
       {"max", {{"type", "number"}}},
       {"probability", {{"type", "number"}, {"exclusiveMinimum", 0}, {"maximum", 1}}}});
  limit["required"] = {"metric"};
  limit["anyOf"] = {{{"required", {"min"}}}, {{"required", {"max"}}}};
  Json lengths = {{"oneOf",
                   {{{"const", "any"}},
                    {{"type", "array"}, {"minItems", 1}, {"items", whole_number(1, 100000)}}}}};
  Json belt = strict_object({{"pitch_mm", number_above(0)},
                             {"center_distance_in", number_above(0)},
                             {"lengths_teeth", std::move(lengths)},
                             {"tolerance_in", number_from(0)}},
                            "The belt between the motor-pulley and wheel-pulley shafts");
  belt["required"] = {"pitch_mm", "center_distance_in", "lengths_teeth"};
  Json belts = strict_object({{"front", belt}, {"rear", belt}});
  belts["minProperties"] = 1;
  Json weight = strict_object({{"base_lb", number_above(0)}, {"max_lb", number_above(0)}},
                              "The robot's mass: base_lb plus the chosen parts' masses, at most "
                              "max_lb");
  weight["required"] = {"base_lb", "max_lb"};
  return strict_object({{"ride_height", std::move(ride_height)},
                        {"wheel_speed_match", {{"oneOf", {by_percent, by_difference}}}},
                        {"belts", std::move(belts)},
                        {"weight", std::move(weight)},
                        {"limits", {{"type", "array"}, {"items", std::move(limit)}}}},
                       "Applied in the order ride_height, wheel_speed_match, belts, weight, "
                       "limits");
}

// The tie-break: one metric to minimise or maximise.
Json then_section() {
  Json then = strict_object({{"minimize", metric_names()}, {"maximize", metric_names()}},
                            "Breaks a tie on the objective before grid order does (across an "
                            "uncertain study's scenarios by the objective's statistic); without "
                            "it the smaller wheel_speed_mismatch_percent does");
  then["oneOf"] = {{{"required", {"minimize"}}}, {{"required", {"maximize"}}}};
  return then;
}

Json objective_section() {
  Json objective = strict_object({{"minimize", metric_names()},
                                  {"maximize", metric_names()},
                                  {"distance_ft", number_above(0)},
                                  {"distance_m", number_above(0)},
                                  {"statistic",
                                   {{"type", "string"},
                                    {"pattern", "^(worst|mean|p[0-9]+(\\.[0-9]+)?)$"},
                                    {"description",
                                     "Across an uncertain study's scenarios: the worst value, "
                                     "the mean or a percentile (nearest rank), e.g. p90"}}},
                                  {"then", then_section()}});
  objective["oneOf"] = {{{"required", {"minimize"}}}, {{"required", {"maximize"}}}};
  objective["not"] = {{"required", {"distance_ft", "distance_m"}}};
  return objective;
}

Json search_budget() {
  return whole_number(1, 1e9,
                      "The whole search's budget of NLopt evaluations: every run draws from it, "
                      "and the search stops where it is spent");
}

Json search_section() {
  Json algorithms = Json::array();
  Json local = Json::array();
  for (const AlgorithmInfo& a : nlopt_algorithms()) {
    algorithms.push_back(a.name);
    if (a.scope == AlgorithmScope::local) local.push_back(a.name);
  }
  Json grid = strict_object({{"method", {{"const", "grid"}}}});
  Json nlopt =
      strict_object({{"method", {{"const", "nlopt"}}},
                     {"algorithm", {{"enum", std::move(algorithms)}}},
                     {"local_algorithm", {{"enum", std::move(local)}}},
                     {"max_evaluations", search_budget()},
                     {"relative_tolerance",
                      {{"type", "number"}, {"exclusiveMinimum", 0}, {"exclusiveMaximum", 1}}},
                     {"seed", whole_number(0, 9007199254740992.0)},
                     {"starts", whole_number(1, kMaxStarts)}});
  nlopt["required"] = {"method"};
  return Json{{"anyOf", {std::move(grid), std::move(nlopt)}}};
}

Json report_section() {
  Json pareto_metric = Json{{"oneOf",
                             {strict_object({{"minimize", metric_names()}}),
                              strict_object({{"maximize", metric_names()}})}}};
  pareto_metric["oneOf"][0]["required"] = {"minimize"};
  pareto_metric["oneOf"][1]["required"] = {"maximize"};
  Json sensitivity = Json::object();
  for (const ParameterInfo& p : parameter_table()) {
    const Json end{{"$ref", "#/definitions/" + std::string(p.name)}};
    sensitivity[p.name] = Json{{"type", "array"}, {"items", end}, {"minItems", 2}, {"maxItems", 2}};
  }
  Json sensitivity_section = strict_object(std::move(sensitivity));
  sensitivity_section["minProperties"] = 1;
  return strict_object({{"pareto",
                         {{"type", "array"},
                          {"minItems", 2},
                          {"uniqueItems", true},
                          {"items", std::move(pareto_metric)}}},
                        {"sensitivity", std::move(sensitivity_section)},
                        {"plots", {{"type", "boolean"}}},
                        {"html", {{"type", "boolean"}}}});
}

// An uncertain parameter: scenario values, or (a real-valued one) a distribution.
Json uncertain_values(const ParameterInfo& p) {
  Json any = discrete_values(p);
  if (!p.is_integer) {
    const Json number{{"$ref", "#/definitions/" + std::string(p.name)}};
    any.push_back(strict_object(
        {{"distribution", {{"const", "uniform"}}}, {"from", number}, {"to", number}}));
    any.back()["required"] = {"distribution", "from", "to"};
    any.push_back(strict_object(
        {{"distribution", {{"const", "normal"}}}, {"mean", number}, {"sd", number_above(0)}}));
    any.back()["required"] = {"distribution", "mean", "sd"};
    any.push_back(strict_object({{"distribution", {{"const", "triangular"}}},
                                 {"from", number},
                                 {"mode", number},
                                 {"to", number}}));
    any.back()["required"] = {"distribution", "from", "mode", "to"};
  }
  return Json{{"anyOf", std::move(any)}};
}

Json uncertainty_section() {
  Json properties = Json::object();
  for (const ParameterInfo& p : parameter_table()) properties[p.name] = uncertain_values(p);
  Json parameters = strict_object(std::move(properties),
                                  "Assumptions, not design choices: scenario values (their grid "
                                  "is the scenarios) or distributions, drawn \"samples\" times");
  parameters["minProperties"] = 1;
  Json section =
      strict_object({{"parameters", std::move(parameters)},
                     {"samples", whole_number(1, kMaxIndexableDesigns)},
                     {"seed", whole_number(0, 9007199254740992.0)},
                     {"sampling", {{"enum", {"sobol", "random"}}}}},
                    "The scenarios every design is judged across (the same for every design)");
  section["required"] = {"parameters"};
  return section;
}

// The match: its duration and a cycle of segments, each an object with one key.
Json match_section() {
  Json segments = Json::array();
  for (const char* key : {"sprint_ft", "sprint_m", "push_s", "turn_deg", "rest_s"}) {
    segments.push_back(strict_object({{key, number_above(0)}}));
    segments.back()["required"] = {key};
  }
  Json match = strict_object(
      {{"duration_s", number_above(0)},
       {"cycle",
        {{"type", "array"},
         {"minItems", 1},
         {"description",
          "The segments in order, repeated until duration_s (the one running then is cut): "
          "sprint_ft or sprint_m (a sprint from rest), push_s (pushing an immovable opponent), "
          "turn_deg (a pivot in place) or rest_s"},
         {"items", {{"oneOf", std::move(segments)}}}}}},
      "A match (physical model): the design runs the cycle until duration_s, its motors' "
      "winding and case temperatures and the pack's charge tracked; needs the four thermal "
      "parameters, and a turn wheelbase_in and track_width_in (docs/match-model.md)");
  match["required"] = {"duration_s", "cycle"};
  return match;
}

}  // namespace

Json study_schema() {
  Json schema{{"$schema", "http://json-schema.org/draft-07/schema#"},
              {"title", "drivesweep study or design"},
              {"description",
               "A drivesweep study (drivesweep validate, run) or design (a study whose "
               "parameters are all single values: drivesweep simulate). Generated by "
               "`drivesweep schema` from the parameter and metric tables; the loader checks "
               "more (a range's from <= to, same_as cycles, the grid's size)."}};
  Json properties{
      {"$schema", {{"type", "string"}, {"description", "This schema's path or URL, for editors"}}},
      {"name",
       {{"type", "string"},
        {"description",
         "The study's name; run writes to it as a folder (made safe) unless --out "
         "says otherwise"}}},
      {"description", {{"type", "string"}}},
      {"model",
       {{"enum", {"spec", "physical"}},
        {"description",
         "The drive model: \"spec\" (the default, the spec's lumped motor line) or "
         "\"physical\" (winding and pack resistance, phase and battery current limits; "
         "docs/physical-model.md)"}}},
      {"parts", parts_section()},
      {"parameters", parameters_section()},
      {"simulation", simulation_section()},
      {"constraints", constraints_section()},
      {"objective", objective_section()},
      {"search", search_section()},
      {"output", strict_object({{"top", whole_number(1, 1e6)}})},
      {"report", report_section()},
      {"baseline", baseline_section()},
      {"uncertainty", uncertainty_section()},
      {"match", match_section()}};
  schema["type"] = "object";
  schema["properties"] = std::move(properties);
  schema["additionalProperties"] = false;
  Json definitions = Json::object();  // one value of each parameter
  for (const ParameterInfo& p : parameter_table()) definitions[p.name] = parameter_number(p);
  schema["definitions"] = std::move(definitions);
  return schema;
}

}  // namespace drivesweep
