#include "search/search_section.hpp"

#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/suggest.hpp"

namespace drivesweep {
namespace {

constexpr std::string_view kKeys[] = {"method",          "algorithm",          "local_algorithm",
                                      "max_evaluations", "relative_tolerance", "seed",
                                      "starts"};
constexpr double kMaxWholeNumber = 1e9;          // evaluations, starts
constexpr double kMaxSeed = 9007199254740992.0;  // 2^53: every whole number below is exact

class SectionReader {
 public:
  SectionReader(const std::string& path, Diagnostics& diag) : path_(path), diag_(diag) {}

  void read(const nlohmann::json& v, SearchOptions& out) {
    check_keys(v);
    if (const auto* a = member(v, "algorithm")) read_name(*a, "algorithm", out.algorithm);
    if (const auto* a = member(v, "local_algorithm")) {
      out.local_algorithm_given = read_name(*a, "local_algorithm", out.local_algorithm);
    }
    if (const auto* m = member(v, "max_evaluations")) {
      if (auto x =
              read_whole(*m, "max_evaluations", kMaxWholeNumber, "must be a whole number >= 1")) {
        out.max_evaluations = static_cast<int>(*x);
      }
    }
    if (const auto* t = member(v, "relative_tolerance")) {
      if (!t->is_number()) {
        value_error("relative_tolerance", *t, "must be a number");
      } else {
        out.relative_tolerance = t->get<double>();
      }
    }
    if (const auto* s = member(v, "seed")) {
      if (auto x = read_whole(*s, "seed", kMaxSeed, "must be a whole number >= 0")) {
        if (*x >= 0) {
          out.seed = static_cast<std::uint64_t>(*x);
        } else {
          value_error("seed", *s, "must be a whole number >= 0");
        }
      }
    }
    if (const auto* s = member(v, "starts")) {
      if (auto x =
              read_whole(*s, "starts", kMaxWholeNumber, "must be a whole number from 1 to 1000")) {
        out.starts = static_cast<int>(*x);
      }
    }
    for (const SearchOptions::SettingProblem& p : out.validate()) {
      diag_.add(path_ + ": /search/" + p.field + " = " + p.value + "; " + p.rule);
    }
  }

 private:
  static const nlohmann::json* member(const nlohmann::json& obj, const char* key) {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  void value_error(std::string_view field, const nlohmann::json& v, const std::string& rule) {
    diag_.add(path_ + ": /search/" + std::string(field) + " = " + describe_json_value(v) + "; " +
              rule);
  }

  void check_keys(const nlohmann::json& v) {
    const std::vector<std::string_view> keys(std::begin(kKeys), std::end(kKeys));
    for (const auto& [key, value] : v.items()) {
      bool known = false;
      for (std::string_view k : keys) known = known || k == key;
      if (!known) {
        diag_.add(path_ + ": /search/" + escape_pointer_token(key) + ": unknown key" +
                  did_you_mean(key, keys));
      }
    }
  }

  bool read_name(const nlohmann::json& v, std::string_view field, std::string& out) {
    if (!v.is_string()) {
      value_error(field, v, "must be an NLopt algorithm name (a string), e.g. \"LN_COBYLA\"");
      return false;
    }
    out = v.get<std::string>();
    return true;
  }

  // A whole number of magnitude <= limit; the option's own range is checked by validate().
  std::optional<double> read_whole(const nlohmann::json& v, std::string_view field, double limit,
                                   const std::string& rule) {
    const double x = v.is_number() ? v.get<double>() : std::nan("");
    if (!v.is_number() || x != std::floor(x) || !(std::fabs(x) <= limit)) {
      value_error(field, v, rule);
      return std::nullopt;
    }
    return x;
  }

  const std::string& path_;
  Diagnostics& diag_;
};

}  // namespace

void read_nlopt_search_section(const nlohmann::json& section, const std::string& path,
                               Diagnostics& diag, SearchOptions& out) {
  SectionReader(path, diag).read(section, out);
}

}  // namespace drivesweep
