#include "drivesweep/study/study_loader.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string_view>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_field.hpp"
#include "drivesweep/io/json_fingerprint.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/units.hpp"
#include "drivesweep/model/validation.hpp"
#include "drivesweep/study/battery_limit_rule.hpp"
#include "drivesweep/study/output_folder.hpp"
#include "study/axis_reader.hpp"
#include "study/belts_section.hpp"
#include "study/match_section.hpp"
#include "study/metric_needs.hpp"
#include "study/part_axes.hpp"
#include "study/parts_reader.hpp"
#include "study/report_section.hpp"
#include "study/search_section.hpp"
#include "study/uncertainty_section.hpp"
#include "study/weight_section.hpp"

namespace drivesweep {
namespace {

// Reads one study document, collecting every problem with its JSON pointer.
class StudyReader {
 public:
  explicit StudyReader(const JsonDocument& doc) : doc_(doc), root_(doc, diag_) {}

  Study read() {
    study_.path = doc_.path;
    study_.name = default_study_name(doc_.path);
    study_.hash = json_fingerprint(doc_.root);
    root_.check_keys({"$schema", "name", "description", "model", "parameters", "simulation",
                      "constraints", "objective", "search", "output", "report", "baseline", "parts",
                      "uncertainty", "match"});
    if (const auto v = root_.member("$schema")) {
      (void)v->string("must be a string: the path or URL of drivesweep's study schema");
    }
    if (const auto v = root_.member("name")) {
      if (auto name = v->string()) study_.name = std::move(*name);
    }
    study_.output_folder = output_folder_name(study_.name, default_study_name(doc_.path));
    if (const auto v = root_.member("description")) {
      if (auto description = v->string()) study_.description = std::move(*description);
    }
    if (const auto v = root_.member("model")) read_model(*v);
    if (const auto v = root_.member("parts")) {
      parts_ = read_parts(*v, doc_.path, model(), diag_, parts_document_);
      parts_unread_ = !parts_;
      if (parts_document_) {
        // The results identify the parts too: the hash covers both documents.
        study_.hash = json_fingerprint(nlohmann::json::array({doc_.root, *parts_document_}));
      }
    }
    if (const auto v = root_.member("parameters")) read_parameters(*v);
    if (const auto v = root_.member("simulation")) read_simulation(*v);
    if (const auto v = root_.member("objective")) read_objective(*v);
    if (const auto v = root_.member("constraints")) read_constraints(*v);
    if (const auto v = root_.member("search")) read_search(*v);
    if (const auto v = root_.member("output")) read_output(*v);
    check_search_takes_parts();
    resolve_links();
    check_base_design();
    check_belt_clearances();
    if (model() == DriveModel::physical) check_physical_design();
    const MetricInputs inputs{.distance = study_.distance_m.has_value(),
                              .centre_of_gravity = cog_given_,
                              .physical_model = model() == DriveModel::physical || model_unread_,
                              .heat_capacity = given("motor_heat_capacity_j_per_k"),
                              .front_belt = belt_given("front"),
                              .rear_belt = belt_given("rear"),
                              .match_model = given_match_model_inputs(root_, study_)};
    check_metric_needs(inputs);
    if (const auto v = root_.member("report")) {
      read_report_section(*v, inputs, study_);
      if (model() == DriveModel::physical) check_sensitivity_battery_limit();
    }
    if (const auto v = root_.member("baseline")) read_baseline(*v);
    if (const auto v = root_.member("uncertainty")) {
      study_.uncertainty = read_uncertainty_section(*v, study_, !model_unread_);
    }
    check_robust_keys();
    read_match_section(root_, !model_unread_, study_);
    diag_.throw_if_any();
    if (parts_) study_.parts = std::move(*parts_);
    study_.warnings = diag_.warnings();
    return std::move(study_);
  }

 private:
  // --- model and parameters ---------------------------------------------------------------
  [[nodiscard]] DriveModel model() const noexcept { return study_.simulation.model; }

  void read_model(const JsonField& v) {
    if (const auto m = v.parsed(parse_drive_model, "must be \"spec\" or \"physical\"")) {
      study_.simulation.model = *m;
    } else {
      model_unread_ = true;  // which parameters and metrics it allows is unknown
    }
  }
  // Why the study's model does not allow the parameter; "" when it does or the model is unread.
  [[nodiscard]] std::string model_rule(const ParameterInfo& info) const {
    return model_unread_ ? std::string() : model_rule_violation(model(), info);
  }

  void read_parameters(const JsonField& params) {
    if (!params.expect_object()) return;
    AxisReader axes;
    std::map<const ParameterInfo*, ParameterAxis> by_parameter;
    std::map<const ParameterInfo*, std::string> set_by_part;  // the kind that sets it
    auto read_part_kind = [&](const JsonMember& m) {
      const PartKind* kind = parts_ ? parts_->find(m.key) : nullptr;
      // Parts that failed to read may name any key: they are reported already.
      if (kind == nullptr) return parts_unread_ && find_parameter(m.key) == nullptr;
      if (auto part_axes = read_part_axis(*kind, m.value)) {
        for (ParameterAxis& a : *part_axes) {
          set_by_part.emplace(a.parameter, kind->name);
          set_by_parts_.insert(std::string(a.parameter->name));
          by_parameter.insert_or_assign(a.parameter, std::move(a));
        }
      }
      return true;
    };
    params.for_each_parameter(
        [&](const ParameterInfo& info, const JsonField& value) {
          if (const std::string rule = model_rule(info); !rule.empty()) {
            value.value_problem(rule);
            return;
          }
          if (auto axis = axes.read(info, value)) by_parameter.emplace(&info, std::move(*axis));
        },
        read_part_kind);
    for (const auto& [p, kind] : set_by_part) {
      if (params.has(p->name)) {
        params.member(kind)->value_problem("sets " + std::string(p->name) + ", which /parameters/" +
                                           std::string(p->name) +
                                           " sets too; give it one way, by the part or directly");
      }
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

  // Where /parameters/NAME is, given in the file or not.
  [[nodiscard]] JsonPlace parameter_place(std::string_view name) const {
    return root_.place().child("parameters").child(name);
  }
  // Whether the file gives the parameter, valid or not, itself or through a part axis.
  [[nodiscard]] bool given(std::string_view name) const {
    const auto params = root_.member("parameters");
    return (params && params->has(name)) || set_by_parts_.contains(std::string(name));
  }

  // Every same_as chain must end at a parameter with values; cycles are errors.
  void resolve_links() {
    for (const ParameterAxis& axis : study_.axes) {
      if (axis.same_as == nullptr) continue;
      const JsonPlace at = parameter_place(axis.parameter->name).child("same_as");
      const std::string target = "\"" + std::string(axis.same_as->name) + "\"";
      if (const std::string rule = model_rule(*axis.same_as); !rule.empty()) {
        at.value_problem(target, rule);
        continue;
      }
      std::set<const ParameterInfo*> visited{axis.parameter};
      const ParameterInfo* link = axis.same_as;
      while (true) {
        if (!visited.insert(link).second) {
          at.value_problem(target, "same_as links form a cycle");
          break;
        }
        const ParameterAxis* next = study_.axis(link);
        if (next == nullptr || next->same_as == nullptr) break;
        link = next->same_as;
      }
      // The linked parameter takes the values of the chain's end: each must meet its own rule.
      for (const double x : values_of(axis).value_or(std::vector<double>{})) {
        if (const std::string rule = parameter_rule_violation(*axis.parameter, x); !rule.empty()) {
          at.value_problem(target, "gives " + std::string(axis.parameter->name) + " = " +
                                       format_value(x) + ", which " + rule);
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
        if (given(at->same_as->name)) return std::nullopt;
        const double table5 = study_.base.*at->same_as->member;
        if (table5 < 0.0) return std::nullopt;  // p or q, not given: check_base_design says so
        return std::vector<double>{table5};
      }
      at = next;
    }
    return at->continuous ? std::vector<double>{at->from, at->to} : at->values;
  }

  // The smallest or the largest value a parameter takes over the study's designs: of its values
  // (a link takes its chain's), or the base design's when the study does not give it; none
  // after a problem reported elsewhere.
  std::optional<double> extreme_value(const char* name, bool largest) const {
    const ParameterInfo* p = find_parameter(name);
    const ParameterAxis* a = study_.axis(p);
    if (a == nullptr) return given(name) ? std::nullopt : std::optional(study_.base.*p->member);
    const auto values = values_of(*a);
    if (!values || values->empty()) return std::nullopt;
    return largest ? *std::max_element(values->begin(), values->end())
                   : *std::min_element(values->begin(), values->end());
  }

  // Whether the file gives /constraints/belts/<axle>, valid or not: a metric of a belt that
  // failed to read is not reported as needing it too.
  [[nodiscard]] bool belt_given(std::string_view axle) const {
    const auto constraints = root_.member("constraints");
    const auto belts = constraints ? constraints->member("belts") : std::nullopt;
    return belts && belts->has(axle);
  }

  // Each belt's centre distance must clear the axle's smallest pulleys.
  void check_belt_clearances() {
    if (!study_.constraints.belts) return;
    const JsonPlace at = root_.place().child("constraints").child("belts");
    auto check = [&](const std::optional<BeltDrive>& belt, const char* axle, const char* pulley,
                     const char* motor_pulley) {
      const auto smallest_pulley = extreme_value(pulley, false);
      const auto smallest_motor_pulley = extreme_value(motor_pulley, false);
      if (belt && smallest_pulley && smallest_motor_pulley) {
        check_belt_clearance(at.child(axle), *belt, *smallest_pulley, *smallest_motor_pulley);
      }
    };
    check(study_.constraints.belts->front, "front", "front_pulley_teeth",
          "front_motor_pulley_teeth");
    check(study_.constraints.belts->rear, "rear", "rear_pulley_teeth", "rear_motor_pulley_teeth");
  }

  void check_base_design() {
    // Scalars were checked where they were read. Every design needs p + q > 0: the smallest p
    // and the smallest q decide it for the whole grid.
    const double p_min = extreme_value("cog_from_rear_contact_in", false).value_or(-1.0);
    const double q_min = extreme_value("cog_to_front_contact_in", false).value_or(-1.0);
    if (p_min >= 0.0 && q_min >= 0.0 && !(p_min + q_min > 0.0)) {
      parameter_place("cog_to_front_contact_in")
          .value_problem(format_value(q_min),
                         "cog_from_rear_contact_in + cog_to_front_contact_in must be > 0 for "
                         "every design (with cog_from_rear_contact_in = " +
                             format_value(p_min) + ")");
    }
    // Given in the file, valid or not: an invalid p is reported once, not also as "missing".
    const bool has_p = given("cog_from_rear_contact_in");
    const bool has_q = given("cog_to_front_contact_in");
    if (has_p != has_q) {
      parameter_place(has_p ? "cog_from_rear_contact_in" : "cog_to_front_contact_in")
          .problem(
              "the normal loads need both cog_from_rear_contact_in and cog_to_front_contact_in");
    }
    cog_given_ = has_p && has_q;
  }

  // docs/physical-model.md: the model needs the motor's resistance, and a battery current limit B
  // must leave the pack a voltage, V_oc - 2 n R_b B > 0, in every design: the largest B, n and
  // R_b with the smallest V_oc decide it.
  void check_physical_design() {
    if (!given("motor_resistance_ohm")) {
      parameter_place("motor_resistance_ohm")
          .problem(
              "missing; \"model\": \"physical\" needs the motor's winding resistance, measured "
              "phase to phase (ohm, > 0)");
    }
    if (!given("esc_battery_current_limit_a")) return;
    const Extremes e = battery_limit_extremes();
    if (!e.complete) return;
    if (!battery_limit_leaves_voltage(e.voltage, e.motors, e.resistance, e.limit)) {
      parameter_place("esc_battery_current_limit_a")
          .value_problem(format_value(e.limit),
                         battery_limit_rule(e.voltage, e.motors, e.resistance) +
                             (e.one_design ? "" : " in every design"));
    }
  }

  // The values that decide V_oc - 2 n R_b B > 0 over the study's designs.
  struct Extremes {
    double voltage = 0, motors = 0, resistance = 0, limit = 0;
    bool complete = false;    // every one was read
    bool one_design = false;  // none of them varies
  };
  Extremes battery_limit_extremes() const {
    const auto v = extreme_value("battery_voltage_v", false);
    const auto n = extreme_value("motors_per_side", true);
    const auto r = extreme_value("battery_resistance_ohm", true);
    const auto b = extreme_value("esc_battery_current_limit_a", true);
    Extremes e;
    e.complete = v && n && r && b;
    if (!e.complete) return e;
    e.voltage = *v;
    e.motors = *n;
    e.resistance = *r;
    e.limit = *b;
    e.one_design = *v == extreme_value("battery_voltage_v", true) &&
                   *n == extreme_value("motors_per_side", false) &&
                   *r == extreme_value("battery_resistance_ohm", false) &&
                   *b == extreme_value("esc_battery_current_limit_a", false);
    return e;
  }

  // A sensitivity range of V_oc, n, R_b or B takes the designs to its low or high end: the
  // battery limit must leave the pack a voltage there too.
  void check_sensitivity_battery_limit() {
    Extremes e = battery_limit_extremes();
    if (!e.complete) return;
    for (const SensitivityRange& r : study_.report.sensitivity) {
      Extremes at = e;
      const std::string_view name = r.parameter->name;
      if (name == "battery_voltage_v") at.voltage = r.low;
      if (name == "motors_per_side") at.motors = r.high;
      if (name == "battery_resistance_ohm") at.resistance = r.high;
      if (name == "esc_battery_current_limit_a") at.limit = r.high;
      if (!given("esc_battery_current_limit_a") && name != "esc_battery_current_limit_a") continue;
      if (battery_limit_leaves_voltage(at.voltage, at.motors, at.resistance, at.limit)) continue;
      root_.place()
          .child("report")
          .child("sensitivity")
          .child(name)
          .value_problem(
              "[" + format_value(r.low) + ", " + format_value(r.high) + "]",
              "takes esc_battery_current_limit_a = " + format_value(at.limit) +
                  " past its rule: " + battery_limit_rule(at.voltage, at.motors, at.resistance));
    }
  }

  // --- baseline ----------------------------------------------------------------------------
  // The parameters a baseline names, with their values.
  using NamedValues = std::vector<std::pair<const ParameterInfo*, double>>;

  // An object of parameter values, or a design file's name (relative to the study).
  void read_baseline(const JsonField& v) {
    if (v.json().is_string()) {
      read_baseline_file(v);
      return;
    }
    if (!v.expect_object("must be an object of parameter values or the name of a design file"))
      return;
    NamedValues named;
    bool read_all = true;  // each value read, so that only the rules between them are left
    v.for_each_parameter([&](const ParameterInfo& info, const JsonField& value) {
      if (const std::string rule = model_rule(info); !rule.empty()) {
        value.value_problem(rule);
      } else if (!value.json().is_number()) {
        value.value_problem("must be a number: a baseline is one design");
      } else if (const auto x = value.parameter_value(info)) {
        named.emplace_back(&info, *x);
        return;
      }
      read_all = false;
    });
    if (read_all) set_baseline("", named, v);
  }

  // The design file `simulate` reads: a study whose parameters are all scalars, of the study's
  // model. Its problems are reported at /baseline, each with the design file's own place.
  void read_baseline_file(const JsonField& v) {
    const std::string name = v.json().get<std::string>();
    const std::string path =
        (std::filesystem::path(doc_.path).parent_path() / name).lexically_normal().string();
    Study design;
    try {
      const JsonDocument doc = read_json_file(path);
      if (doc.root.contains("baseline")) {
        throw InputError(path + ": /baseline: a design file has no baseline of its own");
      }
      design = load_study(doc);
      // The results identify the baseline's design too: the hash covers both documents.
      study_.hash = json_fingerprint(
          parts_document_ ? nlohmann::json::array({doc_.root, *parts_document_, doc.root})
                          : nlohmann::json::array({doc_.root, doc.root}));
    } catch (const InputError& e) {
      for (const std::string& p : e.problems()) v.value_problem("in the design file: " + p);
      return;
    }
    for (const std::string& w : design.warnings) diag_.warn(w);
    if (!model_unread_ && design.simulation.model != model()) {
      v.value_problem("the design file's model is \"" +
                      std::string(to_string(design.simulation.model)) + "\", the study's \"" +
                      std::string(to_string(model())) + "\": they must be the same");
      return;
    }
    NamedValues named;
    for (const ParameterAxis& axis : design.axes) {
      if (axis.same_as != nullptr) continue;  // applied below, from its chain's end
      if (axis.values.size() != 1 || axis.continuous) {
        v.value_problem("in the design file: " + path + ": /parameters/" +
                        std::string(axis.parameter->name) + " = " + axis.written +
                        "; a baseline is one design: give a single value");
        return;
      }
      named.emplace_back(axis.parameter, axis.values.front());
    }
    for (const ParameterAxis& axis : design.axes) {
      if (axis.same_as != nullptr)
        named.emplace_back(axis.parameter, design.base.*design.link_root(axis)->member);
    }
    set_baseline(name, named, v);
  }

  // The study's base design, the named values over it, then the study's same_as links into the
  // parameters the baseline does not name; the rules between parameters checked on the result
  // (reported at /baseline/NAME for parameters, at /baseline for a design file).
  void set_baseline(const std::string& source, const NamedValues& named, const JsonField& v) {
    if (!diag_.empty()) return;  // the study's own problems first: a same_as chain may not end
    Baseline b{source, study_.base};
    for (const auto& [p, x] : named) b.design.*p->member = x;
    for (const ParameterAxis& axis : study_.axes) {
      const bool named_here =
          std::ranges::any_of(named, [&](const auto& n) { return n.first == axis.parameter; });
      if (axis.same_as != nullptr && !named_here) {
        b.design.*axis.parameter->member = b.design.*study_.link_root(axis)->member;
      }
    }
    const std::vector<RangeProblem> problems = validate(b.design, model());
    for (const RangeProblem& p : problems) {
      const std::string rule =
          p.rule == kBatteryLimitRule
              ? battery_limit_rule(b.design.battery_voltage_v, b.design.motors_per_side,
                                   b.design.battery_resistance_ohm)
              : p.rule;
      if (source.empty()) {
        v.place().child(p.field).value_problem(format_value(p.value), rule);
      } else {
        v.value_problem("gives the design " + p.field + " = " + format_value(p.value) + ", which " +
                        rule);
      }
    }
    if (problems.empty()) study_.baseline = std::move(b);
  }

  // --- simulation, objective, constraints, search, output ----------------------------------
  void read_simulation(const JsonField& v) {
    v.check_keys({"method", "time_step_s", "total_time_s"});
    if (const auto m = v.member("method")) {
      if (const auto method = m->parsed(parse_method, "must be \"exact\" or \"euler\"")) {
        study_.simulation.method = *method;
      }
    }
    bool ok = true;
    if (const auto x = v.member("time_step_s")) {
      ok = assign(x->positive(), study_.simulation.time_step_s) && ok;
    }
    if (const auto x = v.member("total_time_s")) {
      ok = assign(x->positive(), study_.simulation.total_time_s) && ok;
    }
    if (!ok) return;
    for (const RangeProblem& p : validate(study_.simulation)) {
      v.place().child(p.field).value_problem(format_value(p.value), p.rule);
    }
  }

  // Stores a value that was read; false when there is none (its problem is reported).
  static bool assign(const std::optional<double>& read, double& out) {
    if (read) out = *read;
    return read.has_value();
  }

  void read_objective(const JsonField& v) {
    if (!v.check_keys({"minimize", "maximize", "distance_ft", "distance_m", "statistic", "then"})) {
      return;
    }
    const auto minimize = v.member("minimize");
    const auto maximize = v.member("maximize");
    if (minimize && maximize) {
      v.problem("give one of \"minimize\" or \"maximize\", not both (one objective)");
    } else if (!minimize && !maximize) {
      v.problem("needs \"minimize\" or \"maximize\" with a metric name");
    } else if (const auto m = (minimize ? *minimize : *maximize).metric()) {
      study_.objective = Objective{*m, maximize.has_value(), std::nullopt, std::nullopt};
    }
    if (const auto statistic = v.member("statistic")) read_statistic(*statistic);
    if (const auto then = v.member("then")) read_then(*then);
    const auto ft = v.member("distance_ft");
    const auto m = v.member("distance_m");
    if (ft && m) {
      v.problem("give \"distance_ft\" or \"distance_m\", not both");
    } else if (ft || m) {
      if (const auto d = (ft ? *ft : *m).positive()) {
        study_.distance_m = ft ? *d * units::kMetresPerFoot : *d;
      }
    }
    if (study_.objective && study_.objective->metric == Metric::time_to_distance_s &&
        !study_.distance_m && !(ft || m)) {
      v.problem("time_to_distance_s needs \"distance_ft\" or \"distance_m\"");
    }
  }

  // The tie-break: {"minimize": metric} or {"maximize": metric}, another metric than the
  // objective's.
  void read_then(const JsonField& v) {
    if (!v.check_keys({"minimize", "maximize"})) return;
    const auto minimize = v.member("minimize");
    const auto maximize = v.member("maximize");
    if (minimize && maximize) {
      v.problem("give one of \"minimize\" or \"maximize\", not both (one tie-break)");
      return;
    }
    if (!minimize && !maximize) {
      // A misspelt key has its own line already.
      if (v.members().empty()) v.problem("needs \"minimize\" or \"maximize\" with a metric name");
      return;
    }
    const JsonField& name = minimize ? *minimize : *maximize;
    const auto m = name.metric();
    if (!m || !study_.objective) return;
    if (*m == study_.objective->metric) {
      name.value_problem("is the objective's own metric: it breaks no tie on it");
      return;
    }
    study_.objective->then = ThenObjective{*m, maximize.has_value()};
  }

  void read_statistic(const JsonField& v) {
    const auto text = v.string("must be \"worst\", \"mean\" or a percentile such as \"p90\"");
    if (!text) return;
    const auto statistic = parse_statistic(*text);
    if (!statistic) {
      v.value_problem("must be \"worst\", \"mean\" or a percentile such as \"p90\"");
    } else if (statistic->kind == RobustStatistic::Kind::percentile &&
               !(statistic->percentile > 0.0 && statistic->percentile <= 100.0)) {
      v.value_problem("a percentile must be in (0, 100]");
    } else if (study_.objective) {
      study_.objective->statistic = statistic;
    }
  }

  // A statistic or a limit's probability needs scenarios to apply to; an uncertain study's
  // objective without a statistic ranks by the worst scenario.
  void check_robust_keys() {
    const JsonPlace objective = root_.place().child("objective");
    if (!study_.uncertainty && !root_.member("uncertainty")) {  // not when it was refused
      if (study_.objective && study_.objective->statistic) {
        objective.child("statistic")
            .value_problem(
                "\"" + to_string(*study_.objective->statistic) + "\"",
                "a statistic needs an \"uncertainty\" block: without scenarios there is one value "
                "per design");
      }
      const JsonPlace limits = root_.place().child("constraints").child("limits");
      for (std::size_t i = 0; i < study_.constraints.limits.size(); ++i) {
        if (study_.constraints.limits[i].probability) {
          limits.child(i)
              .child("probability")
              .value_problem(
                  format_value(*study_.constraints.limits[i].probability),
                  "a probability needs an \"uncertainty\" block: without scenarios a limit holds "
                  "or not");
        }
      }
      return;
    }
    if (study_.objective && !study_.objective->statistic) {
      study_.objective->statistic = RobustStatistic{RobustStatistic::Kind::worst, 0};
    }
    check_pareto_statistic();
  }

  // The Pareto axes of an uncertain study take the objective's statistic (AxisStatistics); a
  // yes/no metric has a worst value and percentiles, but its mean is no yes or no.
  void check_pareto_statistic() {
    if (!study_.objective || study_.objective->statistic->kind != RobustStatistic::Kind::mean) {
      return;
    }
    const JsonPlace pareto = root_.place().child("report").child("pareto");
    for (std::size_t i = 0; i < study_.report.pareto.size(); ++i) {
      const ParetoMetric& m = study_.report.pareto[i];
      if (!info(m.metric).is_boolean) continue;
      pareto.child(i)
          .child(m.maximize ? "maximize" : "minimize")
          .value_problem("\"" + std::string(to_string(m.metric)) + "\"",
                         "a yes/no metric has no mean across the scenarios, and a Pareto axis "
                         "takes the objective's statistic (\"mean\"): rank by \"worst\" or a "
                         "percentile, or take the metric out of /report/pareto");
    }
  }

  void read_constraints(const JsonField& v) {
    v.check_keys({"ride_height", "wheel_speed_match", "belts", "weight", "limits"});
    if (const auto w = v.member("weight")) read_weight(*w);
    if (const auto r = v.member("ride_height")) read_ride_height(*r);
    if (const auto w = v.member("wheel_speed_match")) read_wheel_speed_match(*w);
    if (const auto b = v.member("belts")) study_.constraints.belts = read_belts_section(*b);
    if (const auto l = v.member("limits")) read_limits(*l);
  }

  // The weight budget sets total_weight_lb: the base plus the chosen parts (those of a part axis
  // with a single part here; the grid adds those of the others per design).
  void read_weight(const JsonField& v) {
    study_.constraints.weight = read_weight_section(v);
    if (!study_.constraints.weight) return;
    if (given("total_weight_lb")) {
      parameter_place("total_weight_lb")
          .problem(
              "is set by /constraints/weight (its base_lb plus the chosen parts' masses); "
              "leave it out");
      return;
    }
    double total = study_.constraints.weight->base_lb;
    for (const ParameterAxis& a : study_.axes) {
      if (a.is_part_axis() && a.values.size() == 1) {
        total += part_weight_lb(a.part_mass_g.front(), a.part_per_robot.front(), a.part_per_motor,
                                study_.base);
      }
    }
    study_.base.total_weight_lb = total;
  }

  // The NLopt search has no part axes or weight budget.
  void check_search_takes_parts() {
    if (study_.search != SearchMethod::nlopt) return;
    const JsonPlace at = root_.place().child("search").child("method");
    for (const ParameterAxis& a : study_.axes) {
      if (a.is_part_axis() && a.values.size() > 1) {
        at.value_problem("\"nlopt\"", "the NLopt search cannot vary the part axis /parameters/" +
                                          a.part_kind + "; use \"grid\"");
        return;
      }
    }
    if (study_.constraints.weight) {
      at.value_problem("\"nlopt\"",
                       "the NLopt search does not apply /constraints/weight; use \"grid\"");
    }
  }

  void read_ride_height(const JsonField& v) {
    if (!v.check_keys({"rear_radius_minus_front_radius_in", "tolerance_in"})) return;
    const auto offset = v.member("rear_radius_minus_front_radius_in");
    if (!offset) {
      v.problem("needs \"rear_radius_minus_front_radius_in\" (0.5 on the spec's robot)");
      return;
    }
    RideHeight r;
    bool ok = assign(offset->number(), r.rear_radius_minus_front_radius_in);
    const auto tolerance = v.member("tolerance_in");
    if (tolerance) ok = assign(tolerance->number(), r.tolerance_in) && ok;
    if (!ok) return;
    if (tolerance && r.tolerance_in < 0.0) {
      tolerance->value_problem("must be >= 0");
      return;
    }
    study_.constraints.ride_height = r;
  }

  void read_wheel_speed_match(const JsonField& v) {
    if (!v.check_keys({"max_mismatch_percent", "max_k_sys_difference_m_per_rad"})) return;
    const auto pct = v.member("max_mismatch_percent");
    const auto diff = v.member("max_k_sys_difference_m_per_rad");
    if (pct.has_value() == diff.has_value()) {
      v.problem(
          "give exactly one of \"max_mismatch_percent\" or "
          "\"max_k_sys_difference_m_per_rad\"");
      return;
    }
    const auto x = (pct ? *pct : *diff).non_negative();
    if (!x) return;
    WheelSpeedMatch w;
    (pct ? w.max_mismatch_percent : w.max_k_sys_difference_m_per_rad) = *x;
    study_.constraints.wheel_speed_match = w;
  }

  void read_limits(const JsonField& v) {
    if (!v.json().is_array()) {
      v.value_problem("must be a list of {\"metric\", \"min\"?, \"max\"?}");
      return;
    }
    for (const JsonField& item : v.elements()) {
      if (auto limit = read_limit(item)) study_.constraints.limits.push_back(*limit);
    }
  }

  static std::optional<MetricLimit> read_limit(const JsonField& item) {
    if (!item.check_keys({"metric", "min", "max", "probability"})) return std::nullopt;
    const auto metric = item.member("metric");
    if (!metric) {
      item.problem("needs \"metric\"");
      return std::nullopt;
    }
    const auto m = metric->metric();
    bool ok = m.has_value();
    MetricLimit limit;
    const auto lo = item.member("min");
    const auto hi = item.member("max");
    if (lo) {
      limit.min = lo->number();
      ok = limit.min.has_value() && ok;
    }
    if (hi) {
      limit.max = hi->number();
      ok = limit.max.has_value() && ok;
    }
    if (const auto p = item.member("probability")) {
      limit.probability = p->number();
      if (limit.probability && !(*limit.probability > 0.0 && *limit.probability <= 1.0)) {
        p->value_problem("a probability must be in (0, 1]");
        return std::nullopt;
      }
      ok = limit.probability.has_value() && ok;
    }
    if (!ok) return std::nullopt;
    limit.metric = *m;
    if (!limit.min && !limit.max) {
      item.problem("needs \"min\", \"max\" or both");
      return std::nullopt;
    }
    if (limit.min && limit.max && *limit.min > *limit.max) {
      lo->place().value_problem(
          format_value(*limit.min),
          "must be <= max (" + format_value(*limit.max) + "): the limit can never hold");
      return std::nullopt;
    }
    return limit;
  }

  void read_search(const JsonField& v) {
    const auto m = v.member("method");
    if (m && m->json().is_string() && m->json().get<std::string>() == "nlopt") {
      study_.search = SearchMethod::nlopt;
      read_nlopt_search_section(v, study_.search_options);
      return;
    }
    v.check_keys({"method"});
    if (m && (!m->json().is_string() || m->json().get<std::string>() != "grid")) {
      m->value_problem("must be \"grid\" or \"nlopt\"");
    }
  }

  void read_output(const JsonField& v) {
    v.check_keys({"top"});
    if (const auto t = v.member("top")) {
      if (const auto top = t->whole_number(1, 1e6, "must be a whole number from 1 to 1000000")) {
        study_.top = static_cast<std::size_t>(*top);
      }
    }
  }

  // Checks that need every section read: metrics that need a distance or p and q.
  void check_metric_needs(const MetricInputs& given) {
    const JsonPlace limits = root_.place().child("constraints").child("limits");
    for (std::size_t i = 0; i < study_.constraints.limits.size(); ++i) {
      const std::string need = unmet_need(study_.constraints.limits[i].metric, given);
      if (!need.empty()) limits.child(i).problem(need);
    }
    // An objective's distance is checked where it was read, with the objective's own keys.
    if (study_.objective && study_.objective->metric != Metric::time_to_distance_s) {
      const std::string need = unmet_need(study_.objective->metric, given);
      if (!need.empty()) root_.place().child("objective").problem(need);
    }
    if (study_.objective && study_.objective->then) {
      const std::string need = unmet_need(study_.objective->then->metric, given);
      if (!need.empty()) root_.place().child("objective").child("then").problem(need);
    }
  }

  const JsonDocument& doc_;
  Diagnostics diag_;
  JsonField root_;
  Study study_;
  bool cog_given_ = false;
  bool model_unread_ = false;
  std::optional<PartCatalog> parts_;
  bool parts_unread_ = false;                     // "parts" given, with problems
  std::set<std::string> set_by_parts_;            // the parameters the part axes set
  std::optional<nlohmann::json> parts_document_;  // a parts file's, which the hash covers
};

}  // namespace

std::string default_study_name(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

Study load_study(const JsonDocument& doc) { return StudyReader(doc).read(); }

Study load_study_file(const std::filesystem::path& path) {
  return load_study(read_json_file(path));
}

}  // namespace drivesweep
