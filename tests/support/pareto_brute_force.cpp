#include "support/pareto_brute_force.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace drivesweep::test {

bool plain_dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool strictly = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) strictly = true;
  }
  return strictly;
}

std::vector<RefGroup> all_pairs_front(const std::vector<FrontPoint>& points) {
  std::vector<RefGroup> groups;
  for (const FrontPoint& p : points) {
    bool dominated = false;
    for (const FrontPoint& q : points) dominated = dominated || plain_dominates(q.keys, p.keys);
    if (dominated) continue;
    bool grouped = false;
    for (RefGroup& g : groups) {
      if (g.keys == p.keys) {
        ++g.count;
        g.first = std::min(g.first, p.index);
        grouped = true;
      }
    }
    if (!grouped) groups.push_back({p.keys, p.index, 1});
  }
  std::sort(groups.begin(), groups.end(),
            [](const RefGroup& a, const RefGroup& b) { return a.keys < b.keys; });
  return groups;
}

void expect_same_front(const std::vector<ParetoGroup>& got, const std::vector<RefGroup>& want,
                       const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const std::vector<double> keys(
        got[i].keys.values.begin(),
        got[i].keys.values.begin() + static_cast<std::ptrdiff_t>(got[i].keys.size));
    EXPECT_EQ(got[i].grid_index, want[i].first) << what << " group " << i;
    EXPECT_EQ(got[i].count, want[i].count) << what << " group " << i;
    EXPECT_EQ(keys, want[i].keys) << what << " group " << i;
  }
}

}  // namespace drivesweep::test
