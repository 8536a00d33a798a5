#pragma once
// The strict JSON reader every section of a study file is read with. A JsonField is one value of
// a parsed document together with its JSON pointer; each read either gives the value or adds one
// line to the document's Diagnostics, so that every problem of a file is reported at once:
//   "<file>: <pointer>: <what>"            s.json: /constraints/ride_hieght: unknown key; ...
//   "<file>: <pointer> = <value>; <rule>"  s.json: /parameters/gearbox_reduction/0 = -19; ...
// A field points into its document and its Diagnostics: both must outlive it.

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_document.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"

namespace drivesweep {

// A place in a document (its file and a JSON pointer), whether or not the file holds a value
// there: problems found after reading, such as an option's default that another option rules
// out, are reported at the place they concern.
class JsonPlace {
 public:
  JsonPlace(const std::string& file, std::string pointer, Diagnostics& diagnostics)
      : file_(&file), pointer_(std::move(pointer)), diagnostics_(&diagnostics) {}

  [[nodiscard]] const std::string& file() const noexcept { return *file_; }
  // RFC 6901; "" is the top level.
  [[nodiscard]] const std::string& pointer() const noexcept { return pointer_; }

  // The place of member `key` (escaped as RFC 6901 says) or of element `index`.
  [[nodiscard]] JsonPlace child(std::string_view key) const;
  [[nodiscard]] JsonPlace child(std::size_t index) const;

  // "<file>: <pointer>: <what>" (the top level's pointer shown as "/").
  void problem(std::string_view what) const;
  // "<file>: <pointer> = <shown>; <rule>".
  void value_problem(std::string_view shown, std::string_view rule) const;
  // A warning, "<file>: <pointer> = <shown>; <why>", for a value that is allowed but unlikely.
  void value_warning(std::string_view shown, std::string_view why) const;

 private:
  [[nodiscard]] std::string where() const;  // "<file>: <pointer>", the top level as "/"

  const std::string* file_;
  std::string pointer_;
  Diagnostics* diagnostics_;
};

struct JsonMember;

class JsonField {
 public:
  // The document's top level, reporting to `diagnostics`.
  JsonField(const JsonDocument& doc, Diagnostics& diagnostics)
      : value_(&doc.root), place_(doc.path, "", diagnostics) {}
  JsonField(JsonDocument&&, Diagnostics&) = delete;  // a field cannot outlive its document

  [[nodiscard]] const nlohmann::json& json() const noexcept { return *value_; }
  [[nodiscard]] const JsonPlace& place() const noexcept { return place_; }
  [[nodiscard]] const std::string& pointer() const noexcept { return place_.pointer(); }
  [[nodiscard]] const std::string& file() const noexcept { return place_.file(); }

  // "<file>: <pointer>: <what>".
  void problem(std::string_view what) const { place_.problem(what); }
  // "<file>: <pointer> = <this value, as describe_json_value shows it>; <rule>".
  void value_problem(std::string_view rule) const;

  // --- structure ------------------------------------------------------------------------------
  // Member `key`, or nullopt when it is absent or this is not an object.
  [[nodiscard]] std::optional<JsonField> member(std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const { return member(key).has_value(); }
  // The members of an object, in key order; none when this is not an object.
  [[nodiscard]] std::vector<JsonMember> members() const;
  // The elements of an array, in order; none when this is not an array.
  [[nodiscard]] std::vector<JsonField> elements() const;

  // True for an object; otherwise reports `rule` ("must be an object" unless given) and is false.
  bool expect_object(std::string_view rule = "must be an object") const;
  // expect_object, then every key not in `allowed` reported as "unknown key" with the closest
  // allowed key as a hint. False only when this is not an object (unknown keys are reported and
  // the rest can still be read).
  bool check_keys(std::span<const std::string_view> allowed) const;
  bool check_keys(std::initializer_list<std::string_view> allowed) const {
    return check_keys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }

  // --- typed reads: the value, or nullopt after reporting why not ---------------------------
  // A finite number ("must be a number"); -0 is read as 0, so no "-0" reaches an output file.
  [[nodiscard]] std::optional<double> number() const;
  [[nodiscard]] std::optional<double> positive() const;      // number() and "must be > 0"
  [[nodiscard]] std::optional<double> non_negative() const;  // number() and "must be >= 0"
  // A number that is whole and in [lowest, highest]; otherwise `rule` is reported.
  [[nodiscard]] std::optional<double> whole_number(double lowest, double highest,
                                                   std::string_view rule) const;
  [[nodiscard]] std::optional<std::string> string(std::string_view rule = "must be a string") const;
  [[nodiscard]] std::optional<bool> boolean(std::string_view rule = "must be true or false") const;
  // A string that `parse` (std::string -> std::optional<T>, as parse_method) accepts; `rule`
  // otherwise.
  template <class Parse>
  [[nodiscard]] auto parsed(Parse parse, std::string_view rule) const
      -> decltype(parse(std::string{})) {
    if (value_->is_string()) {
      if (auto v = parse(value_->get<std::string>())) return v;
    }
    value_problem(rule);
    return std::nullopt;
  }

  // A number that meets `parameter`'s rule (parameter_rule_violation); otherwise the rule is
  // reported, followed by `note`. A value outside the parameter's plausible range is read with a
  // warning that says so (implausibility).
  [[nodiscard]] std::optional<double> parameter_value(const ParameterInfo& parameter,
                                                      std::string_view note = "") const;
  // A metric name: "must be a metric name (a string)", or "not a metric" with a did-you-mean.
  [[nodiscard]] std::optional<Metric> metric() const;
  // A parameter name as a value: "must be a parameter name", or "not a parameter" with a hint.
  [[nodiscard]] const ParameterInfo* parameter_name() const;
  // Calls read(const ParameterInfo&, const JsonField&) on each member of an object whose keys
  // name parameters, in key order; a key that names none is reported instead, as "unknown
  // parameter" with a did-you-mean hint. Nothing when this is not an object.
  template <class Read>
  void for_each_parameter(Read&& read) const {
    for_each_parameter(read, [](const JsonMember&) { return false; });
  }
  // for_each_parameter, but a member that `other` (bool(const JsonMember&)) takes is its own.
  template <class Read, class Other>
  void for_each_parameter(Read&& read, Other&& other) const;

 private:
  JsonField(const nlohmann::json& value, JsonPlace place)
      : value_(&value), place_(std::move(place)) {}
  // The parameter `key` names; nullptr after reporting at `at` that it names none.
  static const ParameterInfo* parameter_key(std::string_view key, const JsonPlace& at);

  const nlohmann::json* value_;
  JsonPlace place_;
};

// One member of an object: its key and its value.
struct JsonMember {
  std::string key;
  JsonField value;
};

template <class Read, class Other>
void JsonField::for_each_parameter(Read&& read, Other&& other) const {
  for (const JsonMember& m : members()) {
    if (other(m)) continue;
    if (const ParameterInfo* info = parameter_key(m.key, m.value.place())) read(*info, m.value);
  }
}

}  // namespace drivesweep
