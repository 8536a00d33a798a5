#include "drivesweep/study/study_loader.hpp"
#include "study/metric_name.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/io/suggest.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/model/validation.hpp"
#include "search/search_section.hpp"
#include "study/metric_needs.hpp"
#include "study/report_section.hpp"

namespace drivesweep {
namespace {

using nlohmann::json;

// A parameter axis may hold at most this many values; a larger range is a typo of its step.
constexpr double kMaxAxisValues = 1e7;

std::uint64_t fnv1a(std::string_view text);

// Reads one study document, collecting every problem with its JSON pointer.
class StudyReader {
 public:
  explicit StudyReader(const JsonDocument& doc) : doc_(doc) {}

  Study read() {
    study_.path = doc_.path;
    study_.name = default_study_name(doc_.path);
    study_.hash = fnv1a(doc_.root.dump());
    const json& root = doc_.root;
    check_keys(root, "",
               {"name", "description", "parameters", "simulation", "constraints", "objective",
                "search", "output", "report"});
    if (const json* v = member(root, "name")) read_string(*v, "/name", study_.name);
    if (const json* v = member(root, "description")) {
      read_string(*v, "/description", study_.description);
    }
    if (const json* v = member(root, "parameters")) read_parameters(*v);
    if (const json* v = member(root, "simulation")) read_simulation(*v);
    if (const json* v = member(root, "objective")) read_objective(*v);
    if (const json* v = member(root, "constraints")) read_constraints(*v);
    if (const json* v = member(root, "search")) read_search(*v);
    if (const json* v = member(root, "output")) read_output(*v);
    resolve_links();
    check_base_design();
    const MetricInputs given{.distance = study_.distance_m.has_value(),
                             .centre_of_gravity = cog_given_};
    check_metric_needs(given);
    if (const json* v = member(root, "report"))
      read_report_section(*v, doc_.path, given, study_, diag_);
    diag_.throw_if_any();
    return std::move(study_);
  }

 private:
  // --- generic helpers ---------------------------------------------------------------------
  void error(const std::string& pointer, const std::string& what) {
    diag_.add(doc_.path + ": " + pointer + what);
  }
  void value_error(const std::string& pointer, const json& v, const std::string& rule) {
    error(pointer, " = " + describe_json_value(v) + "; " + rule);
  }

  static const json* member(const json& obj, const char* key) {
    if (!obj.is_object()) return nullptr;
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  static std::string child(const std::string& pointer, std::string_view key) {
    return pointer + "/" + escape_pointer_token(key);
  }

  bool expect_object(const json& v, const std::string& pointer) {
    if (v.is_object()) return true;
    value_error(pointer, v, "must be an object");
    return false;
  }

  // Unknown keys are errors, with the closest allowed key as a hint.
  void check_keys(const json& obj, const std::string& pointer,
                  std::initializer_list<std::string_view> allowed) {
    if (!expect_object(obj, pointer.empty() ? std::string("/") : pointer)) return;
    const std::vector<std::string_view> candidates(allowed);
    for (const auto& [key, value] : obj.items()) {
      bool known = false;
      for (auto a : candidates) known = known || a == key;
      if (!known) error(child(pointer, key), ": unknown key" + did_you_mean(key, candidates));
    }
  }

  bool read_number(const json& v, const std::string& pointer, double& out) {
    if (!v.is_number()) {
      value_error(pointer, v, "must be a number");
      return false;
    }
    out = v.get<double>();
    if (!std::isfinite(out)) {
      value_error(pointer, v, "must be finite");
      return false;
    }
    if (out == 0.0) out = 0.0;  // -0.0 is 0: never a "-0" in an output file
    return true;
  }

  bool read_positive(const json& v, const std::string& pointer, double& out) {
    if (!read_number(v, pointer, out)) return false;
    if (out > 0.0) return true;
    value_error(pointer, v, "must be > 0");
    return false;
  }

  void read_string(const json& v, const std::string& pointer, std::string& out) {
    if (v.is_string()) {
      out = v.get<std::string>();
    } else {
      value_error(pointer, v, "must be a string");
    }
  }

  std::optional<Metric> read_metric(const json& v, const std::string& pointer) {
    std::string rule;
    const auto m = metric_from_json(v, rule);
    if (!m) value_error(pointer, v, rule);
    return m;
  }

  // --- parameters --------------------------------------------------------------------------
  void read_parameters(const json& params) {
    if (!expect_object(params, "/parameters")) return;
    std::vector<std::string_view> names;
    for (const auto& p : parameter_table()) names.push_back(p.name);
    std::map<const ParameterInfo*, ParameterAxis> by_parameter;
    for (const auto& [key, value] : params.items()) {
      const std::string pointer = child("/parameters", key);
      const ParameterInfo* info = find_parameter(key);
      if (info == nullptr) {
        error(pointer, ": unknown parameter" + did_you_mean(key, names));
        continue;
      }
      if (auto axis = read_axis(*info, value, pointer))
        by_parameter.emplace(info, std::move(*axis));
    }
    for (const auto& p : parameter_table()) {
      auto it = by_parameter.find(&p);
      if (it == by_parameter.end()) continue;
      if (it->second.values.size() == 1 && it->second.same_as == nullptr) {
        study_.base.*p.member = it->second.values.front();
      }
      study_.axes.push_back(std::move(it->second));
    }
  }

  bool check_value(const ParameterInfo& info, double value, const std::string& pointer,
                   const json& raw) {
    const std::string rule = parameter_rule_violation(info, value);
    if (rule.empty()) return true;
    value_error(pointer, raw, rule);
    return false;
  }

  std::optional<ParameterAxis> read_axis(const ParameterInfo& info, const json& v,
                                         const std::string& pointer) {
    ParameterAxis axis;
    axis.parameter = &info;
    if (v.is_number()) {
      double x = 0;
      if (!read_number(v, pointer, x) || !check_value(info, x, pointer, v)) return std::nullopt;
      axis.values = {x};
      axis.written = format_value(x);
      return axis;
    }
    if (v.is_array()) return read_list(info, v, pointer, std::move(axis));
    if (v.is_object()) return read_range(info, v, pointer, std::move(axis));
    value_error(pointer, v,
                "must be a number, a list, a {\"from\",\"to\",\"step\"|\"count\"} range or "
                "{\"same_as\": NAME}");
    return std::nullopt;
  }

  std::optional<ParameterAxis> read_list(const ParameterInfo& info, const json& v,
                                         const std::string& pointer, ParameterAxis axis) {
    if (v.empty()) {
      error(pointer, ": empty list; give at least one value");
      return std::nullopt;
    }
    bool ok = true;
    std::set<double> seen;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string p = pointer + "/" + std::to_string(i);
      double x = 0;
      if (!read_number(v[i], p, x) || !check_value(info, x, p, v[i])) {
        ok = false;
        continue;
      }
      if (!seen.insert(x).second) {
        value_error(p, v[i], "appears twice in the list; each value may appear once");
        ok = false;
        continue;
      }
      axis.values.push_back(x);
    }
    if (!ok || !fits_the_grid_index(static_cast<double>(axis.values.size()), pointer, v)) {
      return std::nullopt;
    }
    axis.written = "[";
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      axis.written += (i ? ", " : "") + format_value(axis.values[i]);
    }
    axis.written += "]";
    return axis;
  }

  std::optional<ParameterAxis> read_range(const ParameterInfo& info, const json& v,
                                          const std::string& pointer, ParameterAxis axis) {
    if (const json* target = member(v, "same_as")) return read_same_as(v, *target, pointer, axis);
    check_keys(v, pointer, {"from", "to", "step", "count"});
    const json* from = member(v, "from");
    const json* to = member(v, "to");
    if (from == nullptr || to == nullptr) {
      error(pointer, std::string(": a range needs \"from\" and \"to\"") +
                         " (and \"step\" or \"count\"), or use {\"same_as\": NAME}");
      return std::nullopt;
    }
    bool ok = read_number(*from, pointer + "/from", axis.from) &&
              check_value(info, axis.from, pointer + "/from", *from);
    ok = read_number(*to, pointer + "/to", axis.to) &&
         check_value(info, axis.to, pointer + "/to", *to) && ok;
    const json* step = member(v, "step");
    const json* count = member(v, "count");
    if (step && count) {
      error(pointer, ": give \"step\" or \"count\", not both");
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    if (axis.from > axis.to) {
      error(pointer + "/from", " = " + describe_json_value(*from) + "; must be <= \"to\" (" +
                                   describe_json_value(*to) + ")");
      return std::nullopt;
    }
    if (step) return stepped_range(info, *step, pointer, std::move(axis));
    if (count) return linspace(info, *count, pointer, std::move(axis));
    if (info.is_integer && axis.to - axis.from + 1 > kMaxAxisValues) {
      // A tooth-count interval is searched as the whole numbers in it (search_space.cpp).
      value_error(pointer, v,
                  "a tooth-count interval holds " + format_value(axis.to - axis.from + 1) +
                      " whole numbers; at most 1e7 per axis");
      return std::nullopt;
    }
    axis.continuous = true;
    axis.written = format_value(axis.from) + " to " + format_value(axis.to) + " (continuous)";
    return axis;
  }

  // Whether an axis of n values can be listed: not if it takes the listed grid past what a
  // 64-bit index holds (the grid check would reject it, after listing gigabytes of values).
  bool fits_the_grid_index(double n, const std::string& pointer, const json& raw) {
    if (listed_designs_ * n > kMaxIndexableDesigns) {
      if (!grid_index_overflow_reported_) {  // once: every later axis would say the same
        value_error(pointer, raw,
                    "gives " + format_value(n) + " values, which with the axes before it make " +
                        "more designs than a 64-bit grid index holds (9.2e18)");
      }
      grid_index_overflow_reported_ = true;
      return false;
    }
    listed_designs_ *= n;
    return true;
  }

  std::optional<ParameterAxis> stepped_range(const ParameterInfo& info, const json& step_json,
                                             const std::string& pointer, ParameterAxis axis) {
    double step = 0;
    if (!read_positive(step_json, pointer + "/step", step)) return std::nullopt;
    if (info.is_integer && step != std::floor(step)) {
      value_error(pointer + "/step", step_json, "must be a whole number of teeth");
      return std::nullopt;
    }
    const double span = (axis.to - axis.from) / step;
    if (span + 1 > kMaxAxisValues) {
      // span is infinite for, say, "to": 1e308 with step 0.25: no "inf" in the message.
      const std::string n =
          std::isfinite(span) ? format_value(std::floor(span) + 1) : std::string("more than 1e308");
      value_error(pointer + "/step", step_json, "gives " + n + " values; at most 1e7 per axis");
      return std::nullopt;
    }
    // Values from + i*step, never accumulated; `to` is kept despite round-off in the ratio.
    const auto n = static_cast<std::size_t>(std::floor(span + 1e-9 * std::max(1.0, span))) + 1;
    if (!fits_the_grid_index(static_cast<double>(n), pointer + "/step", step_json)) {
      return std::nullopt;
    }
    axis.values.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      double x = axis.from + static_cast<double>(i) * step;
      if (std::fabs(x - axis.to) <= 1e-9 * std::max(1.0, std::fabs(axis.to))) x = axis.to;
      axis.values.push_back(x);
    }
    axis.written =
        format_value(axis.from) + ".." + format_value(axis.to) + " step " + format_value(step);
    return axis;
  }

  std::optional<ParameterAxis> linspace(const ParameterInfo& info, const json& count_json,
                                        const std::string& pointer, ParameterAxis axis) {
    if (!count_json.is_number() || count_json.get<double>() < 1 ||
        count_json.get<double>() != std::floor(count_json.get<double>())) {
      value_error(pointer + "/count", count_json, "must be a whole number >= 1");
      return std::nullopt;
    }
    const double count = count_json.get<double>();
    if (count > kMaxAxisValues) {
      value_error(pointer + "/count", count_json, "must be <= 1e7 values per axis");
      return std::nullopt;
    }
    const auto n = static_cast<std::size_t>(count);
    if (!fits_the_grid_index(count, pointer + "/count", count_json)) return std::nullopt;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = n == 1       ? axis.from
                       : i + 1 == n ? axis.to
                                    : axis.from + (axis.to - axis.from) * static_cast<double>(i) /
                                                      static_cast<double>(n - 1);
      if (!check_value(info, x, pointer + "/count", count_json)) return std::nullopt;
      axis.values.push_back(x);
    }
    axis.written = format_value(axis.from) + ".." + format_value(axis.to) + ", " +
                   format_value(count) + " values";
    return axis;
  }

  std::optional<ParameterAxis> read_same_as(const json& v, const json& target,
                                            const std::string& pointer, ParameterAxis axis) {
    check_keys(v, pointer, {"same_as"});
    if (!target.is_string()) {
      value_error(pointer + "/same_as", target, "must be a parameter name");
      return std::nullopt;
    }
    const std::string name = target.get<std::string>();
    const ParameterInfo* info = find_parameter(name);
    if (info == nullptr) {
      std::vector<std::string_view> names;
      for (const auto& p : parameter_table()) names.push_back(p.name);
      value_error(pointer + "/same_as", target, "not a parameter" + did_you_mean(name, names));
      return std::nullopt;
    }
    if (info == axis.parameter) {
      value_error(pointer + "/same_as", target, "a parameter cannot be the same as itself");
      return std::nullopt;
    }
    if (info->is_integer != axis.parameter->is_integer) {
      value_error(pointer + "/same_as", target,
                  "links a tooth count and a real-valued parameter; link like with like");
      return std::nullopt;
    }
    axis.same_as = info;
    axis.written = "same as " + name;
    return axis;
  }

  // Every same_as chain must end at a parameter with values; cycles are errors.
  void resolve_links() {
    for (const ParameterAxis& axis : study_.axes) {
      if (axis.same_as == nullptr) continue;
      std::set<const ParameterInfo*> visited{axis.parameter};
      const ParameterInfo* at = axis.same_as;
      while (true) {
        if (!visited.insert(at).second) {
          error(child("/parameters", axis.parameter->name) + "/same_as",
                " = \"" + std::string(axis.same_as->name) + "\"; same_as links form a cycle");
          break;
        }
        const ParameterAxis* next = study_.axis(at);
        if (next == nullptr || next->same_as == nullptr) break;
        at = next->same_as;
      }
      // The linked parameter takes the values of the chain's end: each must meet its own rule.
      for (const double x : values_of(axis).value_or(std::vector<double>{})) {
        if (const std::string rule = parameter_rule_violation(*axis.parameter, x); !rule.empty()) {
          error(child("/parameters", axis.parameter->name) + "/same_as",
                " = \"" + std::string(axis.same_as->name) + "\"; gives " +
                    std::string(axis.parameter->name) + " = " + format_value(x) + ", which " +
                    rule);
          break;
        }
      }
    }
  }

  // The values a parameter's designs take: its own (a continuous interval's ends), or those of
  // the end of its same_as chain (the Table 5 value when the study leaves that out). None after
  // a cycle, a value that failed to read, or a p or q not given: each is reported elsewhere.
  std::optional<std::vector<double>> values_of(const ParameterAxis& axis) const {
    const ParameterAxis* at = &axis;
    std::set<const ParameterInfo*> visited;
    while (at->same_as != nullptr) {
      if (!visited.insert(at->parameter).second) return std::nullopt;
      const ParameterAxis* next = study_.axis(at->same_as);
      if (next == nullptr) {  // left out of the study, or it failed to read
        const json* params = member(doc_.root, "parameters");
        const std::string name(at->same_as->name);
        if (params != nullptr && params->contains(name)) return std::nullopt;
        const double table5 = study_.base.*at->same_as->member;
        if (table5 < 0.0) return std::nullopt;  // p or q, not given: check_base_design says so
        return std::vector<double>{table5};
      }
      at = next;
    }
    return at->continuous ? std::vector<double>{at->from, at->to} : at->values;
  }

  void check_base_design() {
    // Scalars were checked where they were read. Every design needs p + q > 0: the smallest p
    // and the smallest q decide it for the whole grid.
    auto smallest = [&](const char* name) {
      const ParameterAxis* a = study_.axis(find_parameter(name));
      const auto values = a ? values_of(*a) : std::nullopt;  // a link takes its chain's values
      if (!values || values->empty()) return -1.0;
      return *std::min_element(values->begin(), values->end());
    };
    const double p_min = smallest("cog_from_rear_contact_in");
    const double q_min = smallest("cog_to_front_contact_in");
    if (p_min >= 0.0 && q_min >= 0.0 && !(p_min + q_min > 0.0)) {
      error("/parameters/cog_to_front_contact_in",
            " = " + format_value(q_min) + "; cog_from_rear_contact_in + cog_to_front_contact_in " +
                "must be > 0 for every design (with cog_from_rear_contact_in = " +
                format_value(p_min) + ")");
    }
    // Given in the file, valid or not: an invalid p is reported once, not also as "missing".
    const json* params = member(doc_.root, "parameters");
    auto given = [&](const char* name) {
      return params != nullptr && member(*params, name) != nullptr;
    };
    const bool has_p = given("cog_from_rear_contact_in");
    const bool has_q = given("cog_to_front_contact_in");
    if (has_p != has_q) {
      error(has_p ? "/parameters/cog_from_rear_contact_in" : "/parameters/cog_to_front_contact_in",
            ": the normal loads need both cog_from_rear_contact_in and cog_to_front_contact_in");
    }
    cog_given_ = has_p && has_q;
  }

  // --- simulation, objective, constraints, search, output ----------------------------------
  void read_simulation(const json& v) {
    check_keys(v, "/simulation", {"method", "time_step_s", "total_time_s"});
    if (const json* m = member(v, "method")) {
      const auto method = m->is_string() ? parse_method(m->get<std::string>()) : std::nullopt;
      if (method) {
        study_.simulation.method = *method;
        study_.method_given = true;
      } else {
        value_error("/simulation/method", *m, "must be \"exact\" or \"euler\"");
      }
    }
    bool ok = true;
    if (const json* x = member(v, "time_step_s")) {
      ok = read_positive(*x, "/simulation/time_step_s", study_.simulation.time_step_s) && ok;
    }
    if (const json* x = member(v, "total_time_s")) {
      ok = read_positive(*x, "/simulation/total_time_s", study_.simulation.total_time_s) && ok;
    }
    if (!ok) return;
    for (const Problem& p : validate(study_.simulation)) {
      error("/simulation/" + p.field, " = " + format_value(p.value) + "; " + p.rule);
    }
  }

  void read_objective(const json& v) {
    check_keys(v, "/objective", {"minimize", "maximize", "distance_ft", "distance_m"});
    if (!v.is_object()) return;
    const json* minimize = member(v, "minimize");
    const json* maximize = member(v, "maximize");
    if (minimize && maximize) {
      error("/objective", ": give one of \"minimize\" or \"maximize\", not both (one objective)");
    } else if (!minimize && !maximize) {
      error("/objective", ": needs \"minimize\" or \"maximize\" with a metric name");
    } else if (auto m = read_metric(minimize ? *minimize : *maximize,
                                    minimize ? "/objective/minimize" : "/objective/maximize")) {
      study_.objective = Objective{*m, maximize != nullptr};
    }
    const json* ft = member(v, "distance_ft");
    const json* m = member(v, "distance_m");
    if (ft && m) {
      error("/objective", ": give \"distance_ft\" or \"distance_m\", not both");
    } else if (ft || m) {
      double d = 0;
      if (read_positive(ft ? *ft : *m, ft ? "/objective/distance_ft" : "/objective/distance_m",
                        d)) {
        study_.distance_m = ft ? d * units::kMetresPerFoot : d;
      }
    }
    if (study_.objective && study_.objective->metric == Metric::time_to_distance_s &&
        !study_.distance_m && !(ft || m)) {
      error("/objective", ": time_to_distance_s needs \"distance_ft\" or \"distance_m\"");
    }
  }

  void read_constraints(const json& v) {
    check_keys(v, "/constraints", {"ride_height", "wheel_speed_match", "limits"});
    if (const json* r = member(v, "ride_height")) read_ride_height(*r);
    if (const json* w = member(v, "wheel_speed_match")) read_wheel_speed_match(*w);
    if (const json* l = member(v, "limits")) read_limits(*l);
  }

  void read_ride_height(const json& v) {
    const std::string at = "/constraints/ride_height";
    check_keys(v, at, {"rear_radius_minus_front_radius_in", "tolerance_in"});
    if (!v.is_object()) return;
    RideHeight r;
    const json* offset = member(v, "rear_radius_minus_front_radius_in");
    if (offset == nullptr) {
      error(at, ": needs \"rear_radius_minus_front_radius_in\" (0.5 on the spec's robot)");
      return;
    }
    bool ok = read_number(*offset, at + "/rear_radius_minus_front_radius_in",
                          r.rear_radius_minus_front_radius_in);
    if (const json* t = member(v, "tolerance_in")) {
      ok = read_number(*t, at + "/tolerance_in", r.tolerance_in) && ok;
      if (ok && r.tolerance_in < 0.0) {
        value_error(at + "/tolerance_in", *t, "must be >= 0");
        ok = false;
      }
    }
    if (ok) study_.constraints.ride_height = r;
  }

  void read_wheel_speed_match(const json& v) {
    const std::string at = "/constraints/wheel_speed_match";
    check_keys(v, at, {"max_mismatch_percent", "max_k_sys_difference_m_per_rad"});
    if (!v.is_object()) return;
    const json* pct = member(v, "max_mismatch_percent");
    const json* diff = member(v, "max_k_sys_difference_m_per_rad");
    if ((pct == nullptr) == (diff == nullptr)) {
      error(at,
            ": give exactly one of \"max_mismatch_percent\" or "
            "\"max_k_sys_difference_m_per_rad\"");
      return;
    }
    WheelSpeedMatch w;
    double x = 0;
    const std::string key = pct ? "max_mismatch_percent" : "max_k_sys_difference_m_per_rad";
    if (!read_number(pct ? *pct : *diff, at + "/" + key, x)) return;
    if (x < 0.0) {
      value_error(at + "/" + key, pct ? *pct : *diff, "must be >= 0");
      return;
    }
    (pct ? w.max_mismatch_percent : w.max_k_sys_difference_m_per_rad) = x;
    study_.constraints.wheel_speed_match = w;
  }

  void read_limits(const json& v) {
    if (!v.is_array()) {
      value_error("/constraints/limits", v, "must be a list of {\"metric\", \"min\"?, \"max\"?}");
      return;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = "/constraints/limits/" + std::to_string(i);
      const json& item = v[i];
      check_keys(item, at, {"metric", "min", "max"});
      if (!item.is_object()) continue;
      MetricLimit limit;
      const json* metric = member(item, "metric");
      if (metric == nullptr) {
        error(at, ": needs \"metric\"");
        continue;
      }
      auto m = read_metric(*metric, at + "/metric");
      bool ok = m.has_value();
      double x = 0;
      if (const json* lo = member(item, "min")) {
        if (read_number(*lo, at + "/min", x))
          limit.min = x;
        else
          ok = false;
      }
      if (const json* hi = member(item, "max")) {
        if (read_number(*hi, at + "/max", x))
          limit.max = x;
        else
          ok = false;
      }
      if (!ok) continue;
      limit.metric = *m;
      if (!limit.min && !limit.max) {
        error(at, ": needs \"min\", \"max\" or both");
        continue;
      }
      if (limit.min && limit.max && *limit.min > *limit.max) {
        error(at + "/min", " = " + format_value(*limit.min) + "; must be <= max (" +
                               format_value(*limit.max) + "): the limit can never hold");
        continue;
      }
      study_.constraints.limits.push_back(limit);
    }
  }

  void read_search(const json& v) {
    const json* m = member(v, "method");
    if (m != nullptr && m->is_string() && m->get<std::string>() == "nlopt") {
      study_.search = SearchMethod::nlopt;
      read_nlopt_search_section(v, doc_.path, diag_, study_.search_options);
      return;
    }
    check_keys(v, "/search", {"method"});
    if (m != nullptr && (!m->is_string() || m->get<std::string>() != "grid")) {
      value_error("/search/method", *m, "must be \"grid\" or \"nlopt\"");
    }
  }

  void read_output(const json& v) {
    check_keys(v, "/output", {"top"});
    if (const json* t = member(v, "top")) {
      if (!t->is_number() || t->get<double>() < 1 || t->get<double>() > 1e6 ||
          t->get<double>() != std::floor(t->get<double>())) {
        value_error("/output/top", *t, "must be a whole number from 1 to 1000000");
      } else {
        study_.top = static_cast<std::size_t>(t->get<double>());
      }
    }
  }

  // Checks that need every section read: metrics that need a distance or p and q.
  void check_metric_needs(const MetricInputs& given) {
    auto needs = [&](Metric m, const std::string& at) {
      if (const std::string need = unmet_need(m, given); !need.empty()) error(at, ": " + need);
    };
    for (std::size_t i = 0; i < study_.constraints.limits.size(); ++i) {
      needs(study_.constraints.limits[i].metric, "/constraints/limits/" + std::to_string(i));
    }
    // An objective's distance is checked where it was read, with the objective's own keys.
    if (study_.objective && study_.objective->metric != Metric::time_to_distance_s) {
      needs(study_.objective->metric, "/objective");
    }
  }

  const JsonDocument& doc_;
  Diagnostics diag_;
  Study study_;
  bool cog_given_ = false;
  double listed_designs_ = 1.0;  // product of the sizes of the axes listed so far
  bool grid_index_overflow_reported_ = false;
};

// FNV-1a, 64 bit: a stable fingerprint of the study's canonical JSON for results.json.
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (char ch : text) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

std::string default_study_name(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

Study load_study(const JsonDocument& doc) { return StudyReader(doc).read(); }

Study load_study_file(const std::filesystem::path& path) {
  return load_study(read_json_file(path));
}

}  // namespace drivesweep
