#include "drivesweep/io/json_field.hpp"

#include <algorithm>
#include <cmath>

#include "drivesweep/io/name_hint.hpp"
#include "drivesweep/io/suggest.hpp"

namespace drivesweep {

JsonPlace JsonPlace::child(std::string_view key) const {
  return JsonPlace(*file_, pointer_ + "/" + escape_pointer_token(key), *diagnostics_);
}

JsonPlace JsonPlace::child(std::size_t index) const {
  return JsonPlace(*file_, pointer_ + "/" + std::to_string(index), *diagnostics_);
}

std::string JsonPlace::where() const {
  return *file_ + ": " + (pointer_.empty() ? std::string("/") : pointer_);
}

void JsonPlace::problem(std::string_view what) const {
  diagnostics_->add(where() + ": " + std::string(what));
}

void JsonPlace::value_problem(std::string_view shown, std::string_view rule) const {
  diagnostics_->add(where() + " = " + std::string(shown) + "; " + std::string(rule));
}

void JsonPlace::value_warning(std::string_view shown, std::string_view why) const {
  diagnostics_->warn(where() + " = " + std::string(shown) + "; " + std::string(why));
}

void JsonField::value_problem(std::string_view rule) const {
  place_.value_problem(describe_json_value(*value_), rule);
}

std::optional<JsonField> JsonField::member(std::string_view key) const {
  if (!value_->is_object()) return std::nullopt;
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonField(*it, place_.child(key));
}

std::vector<JsonMember> JsonField::members() const {
  std::vector<JsonMember> out;
  if (!value_->is_object()) return out;
  out.reserve(value_->size());
  for (const auto& [key, value] : value_->items()) {
    out.push_back(JsonMember{key, JsonField(value, place_.child(key))});
  }
  return out;
}

std::vector<JsonField> JsonField::elements() const {
  std::vector<JsonField> out;
  if (!value_->is_array()) return out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    out.push_back(JsonField((*value_)[i], place_.child(i)));
  }
  return out;
}

bool JsonField::expect_object(std::string_view rule) const {
  if (value_->is_object()) return true;
  value_problem(rule);
  return false;
}

bool JsonField::check_keys(std::span<const std::string_view> allowed) const {
  if (!expect_object()) return false;
  for (const auto& [key, value] : value_->items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      place_.child(key).problem("unknown key" + did_you_mean(key, allowed));
    }
  }
  return true;
}

std::optional<double> JsonField::number() const {
  if (!value_->is_number()) {
    value_problem("must be a number");
    return std::nullopt;
  }
  const double x = value_->get<double>();
  if (!std::isfinite(x)) {
    value_problem("must be finite");
    return std::nullopt;
  }
  return x == 0.0 ? 0.0 : x;
}

std::optional<double> JsonField::positive() const {
  const auto x = number();
  if (!x || *x > 0.0) return x;
  value_problem("must be > 0");
  return std::nullopt;
}

std::optional<double> JsonField::non_negative() const {
  const auto x = number();
  if (!x || *x >= 0.0) return x;
  value_problem("must be >= 0");
  return std::nullopt;
}

std::optional<double> JsonField::whole_number(double lowest, double highest,
                                              std::string_view rule) const {
  if (value_->is_number()) {
    const double x = value_->get<double>();
    if (x == std::floor(x) && x >= lowest && x <= highest) return x == 0.0 ? 0.0 : x;
  }
  value_problem(rule);
  return std::nullopt;
}

std::optional<double> JsonField::parameter_value(const ParameterInfo& parameter,
                                                 std::string_view note) const {
  const auto x = number();
  if (!x) return std::nullopt;
  const std::string rule = parameter_rule_violation(parameter, *x);
  if (!rule.empty()) {
    value_problem(rule + std::string(note));
    return std::nullopt;
  }
  if (const std::string why = implausibility(parameter, *x); !why.empty()) {
    place_.value_warning(describe_json_value(*value_), why);
  }
  return x;
}

std::optional<std::string> JsonField::string(std::string_view rule) const {
  if (value_->is_string()) return value_->get<std::string>();
  value_problem(rule);
  return std::nullopt;
}

std::optional<bool> JsonField::boolean(std::string_view rule) const {
  if (value_->is_boolean()) return value_->get<bool>();
  value_problem(rule);
  return std::nullopt;
}

std::optional<Metric> JsonField::metric() const {
  const auto name = string("must be a metric name (a string)");
  if (!name) return std::nullopt;
  if (const auto m = parse_metric(*name)) return m;
  value_problem("not a metric" + unknown_name_hint(*name, NameKind::metric));
  return std::nullopt;
}

const ParameterInfo* JsonField::parameter_name() const {
  const auto name = string("must be a parameter name");
  if (!name) return nullptr;
  if (const ParameterInfo* info = find_parameter(*name)) return info;
  value_problem("not a parameter" + unknown_name_hint(*name, NameKind::parameter));
  return nullptr;
}

const ParameterInfo* JsonField::parameter_key(std::string_view key, const JsonPlace& at) {
  if (const ParameterInfo* info = find_parameter(key)) return info;
  at.problem("unknown parameter" + unknown_name_hint(key, NameKind::parameter));
  return nullptr;
}

}  // namespace drivesweep
