#include "study/axis_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "drivesweep/io/number_format.hpp"

namespace drivesweep {
namespace {

// A parameter axis may hold at most this many values; a larger range is a typo of its step.
constexpr double kMaxAxisValues = 1e7;

}  // namespace

std::optional<ParameterAxis> AxisReader::read(const ParameterInfo& info, const JsonField& v) {
  ParameterAxis axis;
  axis.parameter = &info;
  if (v.json().is_number()) {
    const auto x = v.parameter_value(info);
    if (!x) return std::nullopt;
    axis.values = {*x};
    axis.written = format_value(*x);
    return axis;
  }
  if (v.json().is_array()) return read_list(v, std::move(axis));
  if (v.json().is_object()) return read_range(v, std::move(axis));
  v.value_problem(
      "must be a number, a list, a {\"from\",\"to\",\"step\"|\"count\"} range or "
      "{\"same_as\": NAME}");
  return std::nullopt;
}

std::optional<ParameterAxis> AxisReader::read_list(const JsonField& v, ParameterAxis axis) {
  if (v.json().empty()) {
    v.problem("empty list; give at least one value");
    return std::nullopt;
  }
  bool ok = true;
  std::set<double> seen;
  for (const JsonField& element : v.elements()) {
    const auto x = element.parameter_value(*axis.parameter);
    if (!x) {
      ok = false;
    } else if (!seen.insert(*x).second) {
      element.value_problem("appears twice in the list; each value may appear once");
      ok = false;
    } else {
      axis.values.push_back(*x);
    }
  }
  if (!ok || !fits_the_grid_index(static_cast<double>(axis.values.size()), v)) {
    return std::nullopt;
  }
  axis.written = "[";
  for (std::size_t i = 0; i < axis.values.size(); ++i) {
    axis.written += (i ? ", " : "") + format_value(axis.values[i]);
  }
  axis.written += "]";
  return axis;
}

std::optional<ParameterAxis> AxisReader::read_range(const JsonField& v, ParameterAxis axis) {
  if (const auto target = v.member("same_as")) return read_same_as(v, *target, std::move(axis));
  v.check_keys({"from", "to", "step", "count"});
  const auto from = v.member("from");
  const auto to = v.member("to");
  if (!from || !to) {
    v.problem(
        "a range needs \"from\" and \"to\" (and \"step\" or \"count\"), or use "
        "{\"same_as\": NAME}");
    return std::nullopt;
  }
  const ParameterInfo& info = *axis.parameter;
  const auto from_value = from->parameter_value(info);
  const auto to_value = to->parameter_value(info);
  const auto step = v.member("step");
  const auto count = v.member("count");
  if (step && count) {
    v.problem("give \"step\" or \"count\", not both");
    return std::nullopt;
  }
  if (!from_value || !to_value) return std::nullopt;
  axis.from = *from_value;
  axis.to = *to_value;
  if (axis.from > axis.to) {
    from->value_problem("must be <= \"to\" (" + describe_json_value(to->json()) + ")");
    return std::nullopt;
  }
  if (step) return stepped_range(*step, std::move(axis));
  if (count) return linspace(*count, std::move(axis));
  if (info.is_integer) {
    // A whole-number interval is every whole number in it, in a grid and a search alike.
    auto whole = values_by_step(1.0, v, std::move(axis));
    if (whole) whole->written = format_value(whole->from) + ".." + format_value(whole->to);
    return whole;
  }
  axis.continuous = true;
  axis.written = format_value(axis.from) + " to " + format_value(axis.to) + " (continuous)";
  return axis;
}

// Whether an axis of n values can be listed: not if it takes the listed grid past what a 64-bit
// index holds (the grid check would reject it, after listing gigabytes of values).
bool AxisReader::fits_the_grid_index(double n, const JsonField& at) {
  if (listed_designs_ * n > kMaxIndexableDesigns) {
    if (!grid_index_overflow_reported_) {  // once: every later axis would say the same
      at.value_problem("gives " + format_value(n) +
                       " values, which with the axes before it make more designs than a 64-bit "
                       "grid index holds (9.2e18)");
    }
    grid_index_overflow_reported_ = true;
    return false;
  }
  listed_designs_ *= n;
  return true;
}

std::optional<ParameterAxis> AxisReader::stepped_range(const JsonField& step_field,
                                                       ParameterAxis axis) {
  const auto step_value = step_field.positive();
  if (!step_value) return std::nullopt;
  const double step = *step_value;
  if (axis.parameter->is_integer && step != std::floor(step)) {
    step_field.value_problem(whole_number_rule(*axis.parameter));
    return std::nullopt;
  }
  auto stepped = values_by_step(step, step_field, std::move(axis));
  if (stepped) {
    stepped->written = format_value(stepped->from) + ".." + format_value(stepped->to) + " step " +
                       format_value(step);
  }
  return stepped;
}

std::optional<ParameterAxis> AxisReader::values_by_step(double step, const JsonField& at,
                                                        ParameterAxis axis) {
  const double span = (axis.to - axis.from) / step;
  if (span + 1 > kMaxAxisValues) {
    // span is infinite for, say, a step of 1e-320: no "inf" in the message.
    const std::string n =
        std::isfinite(span) ? format_value(std::floor(span) + 1) : std::string("more than 1e308");
    at.value_problem("gives " + n + " values; at most 1e7 per axis");
    return std::nullopt;
  }
  // Values from + i*step, never accumulated; `to` is kept despite round-off in the ratio.
  const auto n = static_cast<std::size_t>(std::floor(span + 1e-9 * std::max(1.0, span))) + 1;
  if (!fits_the_grid_index(static_cast<double>(n), at)) return std::nullopt;
  axis.values.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    double x = axis.from + static_cast<double>(i) * step;
    if (std::fabs(x - axis.to) <= 1e-9 * std::max(1.0, std::fabs(axis.to))) x = axis.to;
    axis.values.push_back(x);
  }
  return axis;
}

std::optional<ParameterAxis> AxisReader::linspace(const JsonField& count_field,
                                                  ParameterAxis axis) {
  const auto count_value = count_field.whole_number(1, std::numeric_limits<double>::infinity(),
                                                    "must be a whole number >= 1");
  if (!count_value) return std::nullopt;
  const double count = *count_value;
  if (count > kMaxAxisValues) {
    count_field.value_problem("must be <= 1e7 values per axis");
    return std::nullopt;
  }
  const auto n = static_cast<std::size_t>(count);
  if (!fits_the_grid_index(count, count_field)) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = n == 1       ? axis.from
                     : i + 1 == n ? axis.to
                                  : axis.from + (axis.to - axis.from) * static_cast<double>(i) /
                                                    static_cast<double>(n - 1);
    if (const std::string rule = parameter_rule_violation(*axis.parameter, x); !rule.empty()) {
      count_field.value_problem(rule);
      return std::nullopt;
    }
    axis.values.push_back(x);
  }
  axis.written = format_value(axis.from) + ".." + format_value(axis.to) + ", " +
                 format_value(count) + " values";
  return axis;
}

std::optional<ParameterAxis> AxisReader::read_same_as(const JsonField& v, const JsonField& target,
                                                      ParameterAxis axis) {
  v.check_keys({"same_as"});
  const ParameterInfo* info = target.parameter_name();
  if (info == nullptr) return std::nullopt;
  if (info == axis.parameter) {
    target.value_problem("a parameter cannot be the same as itself");
    return std::nullopt;
  }
  if (info->is_integer != axis.parameter->is_integer) {
    target.value_problem("links a tooth count and a real-valued parameter; link like with like");
    return std::nullopt;
  }
  axis.same_as = info;
  axis.written = "same as " + std::string(info->name);
  return axis;
}

}  // namespace drivesweep
