#pragma once
// The Pareto front of a list of designs by its definition, for the tests: every design compared
// with every other (O(n^2)), the non-dominated ones grouped by identical keys (a count and the
// lowest grid index), ordered by their keys.

#include <cstdint>
#include <string>
#include <vector>

#include "drivesweep/report/pareto_archive.hpp"

namespace drivesweep::test {

struct FrontPoint {
  std::uint64_t index = 0;
  std::vector<double> keys;  // smaller is better, rounded as the ranking rounds ties
};

struct RefGroup {
  std::vector<double> keys;
  std::uint64_t first = 0;
  std::uint64_t count = 0;
};

// a is no worse than b on every key and better on one.
[[nodiscard]] bool plain_dominates(const std::vector<double>& a, const std::vector<double>& b);
[[nodiscard]] std::vector<RefGroup> all_pairs_front(const std::vector<FrontPoint>& points);

// GoogleTest expectations: the archive's sorted groups are `want` (representative, count, keys).
void expect_same_front(const std::vector<ParetoGroup>& got, const std::vector<RefGroup>& want,
                       const std::string& what);

}  // namespace drivesweep::test
