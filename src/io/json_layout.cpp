#include "drivesweep/io/json_layout.hpp"

#include <algorithm>
#include <cmath>

namespace drivesweep {
namespace {

using ordered_json = nlohmann::ordered_json;

// Lines stay within this many characters where they can.
constexpr std::size_t kLineWidth = 100;

// A whole double as an integer ("30", not "30.0").
ordered_json plain_numbers(const ordered_json& j) {
  if (j.is_number_float()) {
    const double x = j.get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15) {
      return static_cast<std::int64_t>(x);
    }
    return j;
  }
  if (!j.is_structured()) return j;
  ordered_json out = j.is_array() ? ordered_json::array() : ordered_json::object();
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (j.is_array()) {
      out.push_back(plain_numbers(*it));
    } else {
      out[it.key()] = plain_numbers(*it);
    }
  }
  return out;
}

bool holds_scalars_only(const ordered_json& j) {
  return std::none_of(j.begin(), j.end(),
                      [](const ordered_json& v) { return v.is_structured() && !v.empty(); });
}

// One line, with a space after each ':' and ',' ({"from": 16, "to": 24}).
std::string one_line(const ordered_json& j) {
  if (!j.is_structured() || j.empty()) return j.dump();
  const bool array = j.is_array();
  std::string s = array ? "[" : "{";
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it != j.begin()) s += ", ";
    if (!array) s += ordered_json(it.key()).dump() + ": ";
    s += one_line(*it);
  }
  return s + (array ? "]" : "}");
}

void lay_out(const ordered_json& j, std::size_t indent, std::size_t used, std::string& out) {
  const std::string inline_form = one_line(j);
  if (!j.is_structured() || j.empty() ||
      (holds_scalars_only(j) && used + inline_form.size() <= kLineWidth)) {
    out += inline_form;
    return;
  }
  const bool array = j.is_array();
  const std::string pad(indent + 2, ' ');
  out += array ? "[\n" : "{\n";
  for (auto it = j.begin(); it != j.end(); ++it) {
    out += pad;
    std::string key = array ? "" : ordered_json(it.key()).dump() + ": ";
    out += key;
    lay_out(*it, indent + 2, pad.size() + key.size(), out);
    out += std::next(it) == j.end() ? "\n" : ",\n";
  }
  out += std::string(indent, ' ') + (array ? "]" : "}");
}

}  // namespace

std::string readable_json(const ordered_json& j) {
  std::string out;
  lay_out(plain_numbers(j), 0, 0, out);
  return out + "\n";
}

}  // namespace drivesweep
