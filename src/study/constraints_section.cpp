#include "study/constraints_section.hpp"

#include <optional>

#include "drivesweep/io/number_format.hpp"
#include "study/belts_section.hpp"
#include "study/weight_section.hpp"

namespace drivesweep {
namespace {

// The weight budget sets total_weight_lb: the base plus the chosen parts (those of a part axis
// with a single part here; the grid adds those of the others per design).
void read_weight(const JsonField& v, const StudyGivens& givens, Study& study) {
  study.constraints.weight = read_weight_section(v);
  if (!study.constraints.weight) return;
  if (givens.parameter("total_weight_lb")) {
    givens.parameter_place("total_weight_lb")
        .problem(
            "is set by /constraints/weight (its base_lb plus the chosen parts' masses); "
            "leave it out");
    return;
  }
  double total = study.constraints.weight->base_lb;
  for (const ParameterAxis& a : study.axes) {
    if (a.is_part_axis() && a.values.size() == 1) {
      total += part_weight_lb(a.part_mass_g.front(), a.part_per_robot.front(), a.part_per_motor,
                              study.base);
    }
  }
  study.base.total_weight_lb = total;
}

std::optional<RideHeight> read_ride_height(const JsonField& v) {
  if (!v.check_keys({"rear_radius_minus_front_radius_in", "tolerance_in"})) return std::nullopt;
  const auto offset = v.member("rear_radius_minus_front_radius_in");
  if (!offset) {
    v.problem("needs \"rear_radius_minus_front_radius_in\" (0.5 on the spec's robot)");
    return std::nullopt;
  }
  const std::optional<double> difference = offset->number();
  const auto tolerance = v.member("tolerance_in");
  const std::optional<double> tolerance_in =
      tolerance ? tolerance->number() : std::optional(RideHeight{}.tolerance_in);
  if (!difference || !tolerance_in) return std::nullopt;
  if (tolerance && *tolerance_in < 0.0) {
    tolerance->value_problem("must be >= 0");
    return std::nullopt;
  }
  return RideHeight{.rear_radius_minus_front_radius_in = *difference,
                    .tolerance_in = *tolerance_in};
}

std::optional<WheelSpeedMatch> read_wheel_speed_match(const JsonField& v) {
  if (!v.check_keys({"max_mismatch_percent", "max_k_sys_difference_m_per_rad"})) {
    return std::nullopt;
  }
  const auto pct = v.member("max_mismatch_percent");
  const auto diff = v.member("max_k_sys_difference_m_per_rad");
  if (pct.has_value() == diff.has_value()) {
    v.problem(
        "give exactly one of \"max_mismatch_percent\" or "
        "\"max_k_sys_difference_m_per_rad\"");
    return std::nullopt;
  }
  const auto x = (pct ? *pct : *diff).non_negative();
  if (!x) return std::nullopt;
  WheelSpeedMatch w;
  (pct ? w.max_mismatch_percent : w.max_k_sys_difference_m_per_rad) = *x;
  return w;
}

std::optional<MetricLimit> read_limit(const JsonField& item) {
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

void read_limits(const JsonField& v, Study& study) {
  if (!v.json().is_array()) {
    v.value_problem("must be a list of {\"metric\", \"min\"?, \"max\"?}");
    return;
  }
  for (const JsonField& item : v.elements()) {
    if (auto limit = read_limit(item)) study.constraints.limits.push_back(*limit);
  }
}

}  // namespace

void read_constraints_section(const JsonField& v, const StudyGivens& givens, Study& study) {
  v.check_keys({"ride_height", "wheel_speed_match", "belts", "weight", "limits"});
  if (const auto w = v.member("weight")) read_weight(*w, givens, study);
  if (const auto r = v.member("ride_height")) study.constraints.ride_height = read_ride_height(*r);
  if (const auto w = v.member("wheel_speed_match")) {
    study.constraints.wheel_speed_match = read_wheel_speed_match(*w);
  }
  if (const auto b = v.member("belts")) study.constraints.belts = read_belts_section(*b);
  if (const auto l = v.member("limits")) read_limits(*l, study);
}

}  // namespace drivesweep
