#include "study/search_section.hpp"

#include <cstdint>
#include <string_view>

namespace drivesweep {
namespace {

constexpr std::string_view kKeys[] = {"method",          "algorithm",          "local_algorithm",
                                      "max_evaluations", "relative_tolerance", "seed",
                                      "starts"};
constexpr double kMaxWholeNumber = 1e9;          // evaluations, starts
constexpr double kMaxSeed = 9007199254740992.0;  // 2^53: every whole number below is exact
constexpr std::string_view kAlgorithmRule =
    "must be an NLopt algorithm name (a string), e.g. \"LN_COBYLA\"";

// A whole number of magnitude <= kMaxWholeNumber; the option's own range is checked by
// SearchOptions::validate().
std::optional<int> whole_count(const JsonField& v, std::string_view rule) {
  const auto x = v.whole_number(-kMaxWholeNumber, kMaxWholeNumber, rule);
  if (!x) return std::nullopt;
  return static_cast<int>(*x);
}

}  // namespace

void read_nlopt_search_section(const JsonField& section, SearchOptions& out) {
  section.check_keys(kKeys);
  if (const auto a = section.member("algorithm")) {
    if (auto name = a->string(kAlgorithmRule)) out.algorithm = std::move(*name);
  }
  if (const auto a = section.member("local_algorithm")) {
    auto name = a->string(kAlgorithmRule);
    out.local_algorithm_given = name.has_value();
    if (name) out.local_algorithm = std::move(*name);
  }
  if (const auto m = section.member("max_evaluations")) {
    if (const auto x = whole_count(*m, "must be a whole number >= 1")) out.max_evaluations = *x;
  }
  if (const auto t = section.member("relative_tolerance")) {
    if (const auto x = t->number()) out.relative_tolerance = *x;
  }
  if (const auto s = section.member("seed")) {
    if (const auto x = s->whole_number(0, kMaxSeed, "must be a whole number >= 0")) {
      out.seed = static_cast<std::uint64_t>(*x);
    }
  }
  if (const auto s = section.member("starts")) {
    if (const auto x = whole_count(*s, "must be a whole number from 1 to 1000")) out.starts = *x;
  }
  for (const SearchOptions::SettingProblem& p : out.validate()) {
    section.place().child(p.field).value_problem(p.value, p.rule);
  }
}

}  // namespace drivesweep
