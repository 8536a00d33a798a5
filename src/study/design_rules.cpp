#include "study/design_rules.hpp"

#include <set>
#include <string>
#include <string_view>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/validation.hpp"
#include "drivesweep/study/battery_limit_rule.hpp"
#include "study/belts_section.hpp"
#include "study/design_values.hpp"

namespace drivesweep {
namespace {

// The same_as chain from `axis` must not come back to a parameter it has passed.
bool chain_has_cycle(const Study& study, const ParameterAxis& axis) {
  std::set<const ParameterInfo*> visited{axis.parameter};
  const ParameterInfo* link = axis.same_as;
  while (true) {
    if (!visited.insert(link).second) return true;
    const ParameterAxis* next = study.axis(link);
    if (next == nullptr || next->same_as == nullptr) return false;
    link = next->same_as;
  }
}

// The values that decide V_oc - 2 n R_b B > 0 over the study's designs.
struct BatteryLimitExtremes {
  double voltage = 0, motors = 0, resistance = 0, limit = 0;
  bool complete = false;    // every one was read
  bool one_design = false;  // none of them varies
};

BatteryLimitExtremes battery_limit_extremes(const DesignValues& values) {
  const auto v = values.smallest("battery_voltage_v");
  const auto n = values.largest("motors_per_side");
  const auto r = values.largest("battery_resistance_ohm");
  const auto b = values.largest("esc_battery_current_limit_a");
  BatteryLimitExtremes e;
  e.complete = v && n && r && b;
  if (!e.complete) return e;
  e.voltage = *v;
  e.motors = *n;
  e.resistance = *r;
  e.limit = *b;
  e.one_design = *v == values.largest("battery_voltage_v") &&
                 *n == values.smallest("motors_per_side") &&
                 *r == values.smallest("battery_resistance_ohm") &&
                 *b == values.smallest("esc_battery_current_limit_a");
  return e;
}

}  // namespace

void check_same_as_links(const Study& study, const StudyGivens& givens) {
  const DesignValues values(study, givens);
  for (const ParameterAxis& axis : study.axes) {
    if (axis.same_as == nullptr) continue;
    const JsonPlace at = givens.parameter_place(axis.parameter->name).child("same_as");
    const std::string target = "\"" + std::string(axis.same_as->name) + "\"";
    if (const std::string rule = givens.model_rule(study.simulation.model, *axis.same_as);
        !rule.empty()) {
      at.value_problem(target, rule);
      continue;
    }
    if (chain_has_cycle(study, axis)) at.value_problem(target, "same_as links form a cycle");
    // The linked parameter takes the values of the chain's end: each must meet its own rule.
    for (const double x : values.of(axis).value_or(std::vector<double>{})) {
      if (const std::string rule = parameter_rule_violation(*axis.parameter, x); !rule.empty()) {
        at.value_problem(target, "gives " + std::string(axis.parameter->name) + " = " +
                                     format_value(x) + ", which " + rule);
        break;
      }
    }
  }
}

void check_centre_of_gravity(const Study& study, const StudyGivens& givens) {
  // Scalars were checked where they were read. Every design needs p + q > 0: the smallest p
  // and the smallest q decide it for the whole grid.
  const DesignValues values(study, givens);
  const double p_min = values.smallest("cog_from_rear_contact_in").value_or(-1.0);
  const double q_min = values.smallest("cog_to_front_contact_in").value_or(-1.0);
  if (p_min >= 0.0 && q_min >= 0.0 && !(p_min + q_min > 0.0)) {
    givens.parameter_place("cog_to_front_contact_in")
        .value_problem(format_value(q_min),
                       "cog_from_rear_contact_in + cog_to_front_contact_in must be > 0 for "
                       "every design (with cog_from_rear_contact_in = " +
                           format_value(p_min) + ")");
  }
  // Given in the file, valid or not: an invalid p is reported once, not also as "missing".
  const bool has_p = givens.parameter("cog_from_rear_contact_in");
  const bool has_q = givens.parameter("cog_to_front_contact_in");
  if (has_p != has_q) {
    givens.parameter_place(has_p ? "cog_from_rear_contact_in" : "cog_to_front_contact_in")
        .problem("the normal loads need both cog_from_rear_contact_in and cog_to_front_contact_in");
  }
}

void check_belt_clearances(const Study& study, const StudyGivens& givens) {
  if (!study.constraints.belts) return;
  const DesignValues values(study, givens);
  const JsonPlace at = givens.root.place().child("constraints").child("belts");
  auto check = [&](const std::optional<BeltDrive>& belt, const char* axle, const char* pulley,
                   const char* motor_pulley) {
    const auto smallest_pulley = values.smallest(pulley);
    const auto smallest_motor_pulley = values.smallest(motor_pulley);
    if (belt && smallest_pulley && smallest_motor_pulley) {
      check_belt_clearance(at.child(axle), *belt, *smallest_pulley, *smallest_motor_pulley);
    }
  };
  check(study.constraints.belts->front, "front", "front_pulley_teeth", "front_motor_pulley_teeth");
  check(study.constraints.belts->rear, "rear", "rear_pulley_teeth", "rear_motor_pulley_teeth");
}

// A battery current limit B must leave the pack a voltage, V_oc - 2 n R_b B > 0, in every
// design: the largest B, n and R_b with the smallest V_oc decide it.
void check_physical_design(const Study& study, const StudyGivens& givens) {
  if (study.simulation.model != DriveModel::physical) return;
  if (!givens.parameter("motor_resistance_ohm")) {
    givens.parameter_place("motor_resistance_ohm")
        .problem(
            "missing; \"model\": \"physical\" needs the motor's winding resistance, measured "
            "phase to phase (ohm, > 0)");
  }
  if (!givens.parameter("esc_battery_current_limit_a")) return;
  const BatteryLimitExtremes e = battery_limit_extremes(DesignValues(study, givens));
  if (!e.complete) return;
  if (!battery_limit_leaves_voltage(e.voltage, e.motors, e.resistance, e.limit)) {
    givens.parameter_place("esc_battery_current_limit_a")
        .value_problem(format_value(e.limit),
                       battery_limit_rule(e.voltage, e.motors, e.resistance) +
                           (e.one_design ? "" : " in every design"));
  }
}

// A sensitivity range takes the designs to its low or high end.
void check_sensitivity_battery_limit(const Study& study, const StudyGivens& givens) {
  if (study.simulation.model != DriveModel::physical) return;
  const BatteryLimitExtremes e = battery_limit_extremes(DesignValues(study, givens));
  if (!e.complete) return;
  const bool limit_given = givens.parameter("esc_battery_current_limit_a");
  for (const SensitivityRange& r : study.report.sensitivity) {
    BatteryLimitExtremes at = e;
    const std::string_view name = r.parameter->name;
    if (name == "battery_voltage_v") at.voltage = r.low;
    if (name == "motors_per_side") at.motors = r.high;
    if (name == "battery_resistance_ohm") at.resistance = r.high;
    if (name == "esc_battery_current_limit_a") at.limit = r.high;
    if (!limit_given && name != "esc_battery_current_limit_a") continue;
    if (battery_limit_leaves_voltage(at.voltage, at.motors, at.resistance, at.limit)) continue;
    givens.root.place()
        .child("report")
        .child("sensitivity")
        .child(name)
        .value_problem(
            "[" + format_value(r.low) + ", " + format_value(r.high) + "]",
            "takes esc_battery_current_limit_a = " + format_value(at.limit) +
                " past its rule: " + battery_limit_rule(at.voltage, at.motors, at.resistance));
  }
}

}  // namespace drivesweep
