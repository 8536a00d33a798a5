#include "drivesweep/io/template_reader.hpp"

#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/text_file.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/validation.hpp"
#include "io/utf8.hpp"

namespace drivesweep {
namespace {

// One value line of the template, in the template's order (so missing lines are reported in
// the order the user sees them). `name` is the product name: a design parameter, or a
// SimulationSettings field when `setting` is set.
struct TemplateLine {
  std::string_view label;
  std::string_view name;
  double SimulationSettings::*setting = nullptr;
};

constexpr std::array kLines{
    TemplateLine{"TotalSimulationTime (s)", "total_time_s", &SimulationSettings::total_time_s},
    TemplateLine{"TimeStep (s)", "time_step_s", &SimulationSettings::time_step_s},
    TemplateLine{"Gearbox Reduction", "gearbox_reduction"},
    TemplateLine{"Front Wheel Diameter (in)", "front_wheel_diameter_in"},
    TemplateLine{"Front Pulley Teeth", "front_pulley_teeth"},
    TemplateLine{"Motor Pulley Corresponding to Front Pulley Teeth", "front_motor_pulley_teeth"},
    TemplateLine{"Rear Wheel Diameter (in)", "rear_wheel_diameter_in"},
    TemplateLine{"Rear Pulley Teeth", "rear_pulley_teeth"},
    TemplateLine{"Motor Pulley Corresponding to Rear Pulley Teeth", "rear_motor_pulley_teeth"},
    TemplateLine{"Speed_Factor", "speed_factor"},
    TemplateLine{"Drivetrain_Efficiency", "drivetrain_efficiency"},
    TemplateLine{"Kv (rpm/Volt)", "motor_kv_rpm_per_volt"},
    TemplateLine{"Current Limit (Amps)", "current_limit_a"},
    TemplateLine{"Battery Voltage (V)", "battery_voltage_v"},
    TemplateLine{"Coefficient of Friction", "friction_coefficient"},
    TemplateLine{"Total Weight (lb)", "total_weight_lb"},
};

constexpr std::string_view kBlank = " \t\r";
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(kBlank);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kBlank) - first + 1);
}

// The label with its ends trimmed and each inner run of spaces and tabs made one space.
std::string normalize_label(std::string_view raw) {
  std::string out;
  bool in_blank = false;
  for (const char c : trim(raw)) {
    if (c == ' ' || c == '\t') {
      in_blank = true;
      continue;
    }
    if (in_blank) out += ' ';
    in_blank = false;
    out += c;
  }
  return out;
}

std::optional<std::size_t> find_line(std::string_view label) {
  for (std::size_t i = 0; i < kLines.size(); ++i) {
    if (kLines[i].label == label) return i;
  }
  return std::nullopt;
}

// A "Label: value" line: the label normalized, the value trimmed. Lines without ':' give none.
struct LabelledLine {
  std::string label;
  std::string_view value;
};

std::optional<LabelledLine> split_line(std::string_view line) {
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  return LabelledLine{normalize_label(line.substr(0, colon)), trim(line.substr(colon + 1))};
}

// Calls f(line_number, line) for each line of the text ('\n' or "\r\n" endings; 1-based).
template <typename F>
void for_each_line(std::string_view text, F&& f) {
  std::size_t number = 1;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    f(number, text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
    ++number;
  }
}

// The whole text as one finite number, or why it is not one.
struct Number {
  double value = 0;
  std::string_view problem;  // empty when value is good
};

Number parse_number(std::string_view text) {
  std::string_view digits = text;
  // from_chars takes no '+'; the old calculator's stod did, so a leading one is accepted.
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  Number out;
  const char* const end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, out.value);
  if (ec == std::errc::result_out_of_range) {
    out.problem = "is out of range";
  } else if (ec != std::errc{} || ptr != end) {
    out.problem = "is not a number";
  } else if (!std::isfinite(out.value)) {
    out.problem = "is not a finite number";
  }
  if (out.value == 0.0) out.value = 0.0;  // "-0" is 0: never a "-0" in an output file
  return out;
}

}  // namespace

TemplateContents parse_template(std::string_view text, const std::string& path_for_messages) {
  if (text.starts_with(kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(path_for_messages + ": file is empty");
  }
  // Binary data and non-UTF-8 text are reported where they start, not as 16 missing lines.
  if (text::starts_with_utf16_bom(text)) {
    throw InputError(path_for_messages +
                     ": UTF-16 text (it starts with a UTF-16 byte order mark); save it as UTF-8");
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const text::TextPosition p = text::position_of(text, nul);
    throw InputError(path_for_messages + ":" + std::to_string(p.line) + ":" +
                     std::to_string(p.column) +
                     ": a NUL byte: binary data, not a DrivetrainInputTemplate.txt text file");
  }
  if (const std::size_t bad = text::first_invalid_utf8(text); bad != std::string_view::npos) {
    const text::TextPosition p = text::position_of(text, bad);
    throw InputError(path_for_messages + ":" + std::to_string(p.line) + ":" +
                     std::to_string(p.column) + ": not valid UTF-8; save the template as UTF-8");
  }

  TemplateContents out;
  Diagnostics diagnostics;
  // Per template line: where it was first seen (0: not seen) and its value text, if it parsed.
  std::array<std::size_t, kLines.size()> line_number{};
  std::array<std::optional<std::string_view>, kLines.size()> value_text{};

  const auto at = [&](std::size_t number) {
    return path_for_messages + ":" + std::to_string(number) + ": ";
  };

  for_each_line(text, [&](std::size_t number, std::string_view line) {
    const std::optional<LabelledLine> labelled = split_line(line);
    if (!labelled) return;
    const std::optional<std::size_t> index = find_line(labelled->label);
    if (!index) return;  // comment, header or a line the template does not read
    const TemplateLine& entry = kLines[*index];
    const std::string where = at(number) + std::string(entry.label);

    if (line_number[*index] != 0) {
      diagnostics.add(where + ": duplicate entry (first on line " +
                      std::to_string(line_number[*index]) + ")");
      return;
    }
    line_number[*index] = number;

    const std::string_view value = labelled->value;
    if (value.empty()) {
      diagnostics.add(where + ": missing value");
      return;
    }
    const Number parsed = parse_number(value);
    if (!parsed.problem.empty()) {
      diagnostics.add(where + ": value \"" + std::string(value) + "\" " +
                      std::string(parsed.problem));
      return;
    }

    if (entry.setting != nullptr) {  // checked below, together with the other setting
      out.settings.*entry.setting = parsed.value;
      value_text[*index] = value;
      return;
    }
    const ParameterInfo* info = find_parameter(entry.name);
    assert(info != nullptr && "every template line names a design parameter or a setting");
    if (const std::string rule = parameter_rule_violation(*info, parsed.value); !rule.empty()) {
      diagnostics.add(where + " = " + std::string(value) + "; " + rule + " (" +
                      std::string(entry.name) + ")");
      return;
    }
    if (const std::string why = implausibility(*info, parsed.value); !why.empty()) {
      diagnostics.warn(where + " = " + std::string(value) + "; " + why + " (" +
                       std::string(entry.name) + ")");
    }
    out.design.*(info->member) = parsed.value;
    value_text[*index] = value;
  });

  for (std::size_t i = 0; i < kLines.size(); ++i) {
    if (line_number[i] == 0) {
      diagnostics.add(path_for_messages + ": missing line \"" + std::string(kLines[i].label) +
                      ": VALUE\"");
    }
  }

  // The settings' rules relate the two values, so they are checked only when both were read.
  const auto both_settings_read = [&] {
    for (std::size_t i = 0; i < kLines.size(); ++i) {
      if (kLines[i].setting != nullptr && !value_text[i]) return false;
    }
    return true;
  };
  if (both_settings_read()) {
    for (const RangeProblem& problem : validate(out.settings)) {
      for (std::size_t i = 0; i < kLines.size(); ++i) {
        if (kLines[i].name != problem.field) continue;
        diagnostics.add(at(line_number[i]) + std::string(kLines[i].label) + " = " +
                        std::string(*value_text[i]) + "; " + problem.rule + " (" + problem.field +
                        ")");
      }
    }
  }

  diagnostics.throw_if_any();
  out.warnings = diagnostics.warnings();
  return out;
}

TemplateContents read_template(const std::filesystem::path& path) {
  return parse_template(read_text_file(path), path.string());
}

bool looks_like_template(std::string_view text) {
  bool found = false;
  for_each_line(text, [&](std::size_t, std::string_view line) {
    const std::optional<LabelledLine> labelled = split_line(line);
    if (labelled &&
        (labelled->label == "Gearbox Reduction" || labelled->label == "TotalSimulationTime (s)")) {
      found = true;
    }
  });
  return found;
}

}  // namespace drivesweep
