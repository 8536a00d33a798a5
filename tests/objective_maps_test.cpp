// Tests of the heat map's data (src/report/objective_maps.cpp): each cell against a plain
// minimum over the feasible designs, the choice of the two axes against the documented rule
// recomputed here, and independence of the number of threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "drivesweep/report/objective_maps.hpp"
#include "drivesweep/report/review_observer.hpp"
#include "drivesweep/sweep/evaluator.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// Front and rear wheel are tied by the ride-height rule (only a diagonal is feasible).
constexpr std::string_view kStudy = R"({
  "parameters": {
    "current_limit_a": [40, 60, 80, 100],
    "front_wheel_diameter_in": [2, 2.5, 3, 3.5],
    "front_pulley_teeth": {"from": 12, "to": 30, "step": 2},
    "rear_wheel_diameter_in": [3, 3.5, 4, 4.5],
    "rear_pulley_teeth": {"same_as": "front_pulley_teeth"}
  },
  "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.5},
                  "limits": [{"metric": "traction_ratio", "min": 1.0}]},
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "report": {"plots": true}
})";

using Cell = std::pair<double, double>;  // (x value, y value)

struct Plain {
  std::map<const ParameterInfo*, std::map<double, double>> best_by_value;
  std::map<std::pair<const ParameterInfo*, const ParameterInfo*>, std::map<Cell, double>> cells;
};

// The best objective at every value and every pair of values, by a loop over the grid.
Plain plain_maps(const Study& study, const std::vector<const ParameterInfo*>& swept) {
  const Grid grid(study);
  const Evaluator evaluator(study);
  Plain p;
  for (std::uint64_t i = 0; i < grid.size(); ++i) {
    const Design d = grid.design_at(i);
    const Evaluation e = evaluator.evaluate(d);
    if (e.verdict != Verdict::feasible) continue;
    for (const ParameterInfo* a : swept) {
      auto [it, fresh] = p.best_by_value[a].emplace(d.*a->member, e.objective);
      if (!fresh) it->second = std::min(it->second, e.objective);
      for (const ParameterInfo* b : swept) {
        if (a == b) continue;
        auto [c, added] = p.cells[{a, b}].emplace(Cell{d.*a->member, d.*b->member}, e.objective);
        if (!added) c->second = std::min(c->second, e.objective);
      }
    }
  }
  return p;
}

double spread(const std::map<double, double>& best) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& [value, objective] : best) {
    lo = std::min(lo, objective);
    hi = std::max(hi, objective);
  }
  return hi - lo;
}

double fill(const std::map<Cell, double>& cells) {
  std::set<double> xs, ys;
  for (const auto& [cell, objective] : cells) {
    xs.insert(cell.first);
    ys.insert(cell.second);
  }
  return static_cast<double>(cells.size()) / static_cast<double>(xs.size() * ys.size());
}

std::optional<HeatMap> heat_map_of(const Study& study, unsigned jobs) {
  SweepOptions o;
  o.jobs = jobs;
  o.make_observer = review_observer_factory(study);
  const SweepResult r = run_sweep(study, o);
  return review_observer(r)->maps()->heat_map();
}

TEST(ObjectiveMaps, ChoosesThePairTheRuleNamesAndFillsItsCellsWithTheBest) {
  const Study study = test::study_from(kStudy, "t.json");
  const std::vector<const ParameterInfo*> swept{
      find_parameter("current_limit_a"), find_parameter("front_wheel_diameter_in"),
      find_parameter("front_pulley_teeth"), find_parameter("rear_wheel_diameter_in")};
  const Plain p = plain_maps(study, swept);

  // The rule: among pairs with at least half their cells filled, the largest sum of spreads.
  std::pair<const ParameterInfo*, const ParameterInfo*> want{nullptr, nullptr};
  double best_score = -1;
  for (std::size_t i = 0; i < swept.size(); ++i) {
    for (std::size_t j = i + 1; j < swept.size(); ++j) {
      const double score =
          spread(p.best_by_value.at(swept[i])) + spread(p.best_by_value.at(swept[j]));
      if (fill(p.cells.at({swept[i], swept[j]})) >= 0.5 && score > best_score) {
        best_score = score;
        want = {swept[i], swept[j]};
      }
    }
  }
  // The wheels are tied by the ride height: never chosen.
  EXPECT_LT(fill(p.cells.at({swept[1], swept[3]})), 0.5);
  ASSERT_NE(want.first, nullptr);

  const auto h = heat_map_of(study, 1);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->x, want.first);
  EXPECT_EQ(h->y, want.second);
  EXPECT_DOUBLE_EQ(h->x_spread, spread(p.best_by_value.at(want.first)));
  const auto& cells = p.cells.at(want);
  ASSERT_EQ(h->best.size(), h->x_values.size() * h->y_values.size());
  EXPECT_TRUE(std::is_sorted(h->x_values.begin(), h->x_values.end()));
  std::size_t filled = 0;
  for (std::size_t iy = 0; iy < h->y_values.size(); ++iy) {
    for (std::size_t ix = 0; ix < h->x_values.size(); ++ix) {
      const double got = h->best[iy * h->x_values.size() + ix];
      const auto it = cells.find({h->x_values[ix], h->y_values[iy]});
      if (it == cells.end()) {
        EXPECT_TRUE(std::isnan(got)) << ix << ", " << iy;
      } else {
        ++filled;
        EXPECT_EQ(got, it->second) << ix << ", " << iy;
      }
    }
  }
  EXPECT_EQ(filled, cells.size());
}

// The centre of gravity sets the normal loads only: every value of it reaches the same best
// time, so it moves the objective not at all. The wheels move it but are tied together by the
// ride height (a diagonal, a quarter of the cells). The rule once took the largest sum of
// spreads among the untied pairs, front wheel x centre of gravity (0 added); it now keeps to
// the parameters that move the objective and shows the wheels' pair.
constexpr std::string_view kFlatAxisStudy = R"({
  "parameters": {
    "front_wheel_diameter_in": [2, 2.5, 3, 3.5],
    "rear_wheel_diameter_in": [2.5, 3, 3.5, 4],
    "cog_from_rear_contact_in": [4, 5, 6],
    "cog_to_front_contact_in": 6
  },
  "constraints": {"ride_height": {"rear_radius_minus_front_radius_in": 0.25}},
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "report": {"plots": true}
})";

TEST(ObjectiveMaps, AParameterThatMovesNoBestObjectiveIsNotAnAxis) {
  const Study study = test::study_from(kFlatAxisStudy, "t.json");
  const ParameterInfo* front = find_parameter("front_wheel_diameter_in");
  const ParameterInfo* rear = find_parameter("rear_wheel_diameter_in");
  const ParameterInfo* cog = find_parameter("cog_from_rear_contact_in");
  const Plain p = plain_maps(study, {front, rear, cog});
  ASSERT_EQ(spread(p.best_by_value.at(cog)), 0.0);
  ASSERT_GT(spread(p.best_by_value.at(front)), 0.01);
  EXPECT_DOUBLE_EQ(fill(p.cells.at({front, rear})), 0.25);
  EXPECT_DOUBLE_EQ(fill(p.cells.at({front, cog})), 1.0);

  const auto h = heat_map_of(study, 2);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->x, front);
  EXPECT_EQ(h->y, rear);
  EXPECT_NE(h->why.find("tied together by a constraint"), std::string::npos) << h->why;
}

TEST(ObjectiveMaps, TheSameForAnyNumberOfThreads) {
  const Study study = test::study_from(kStudy, "t.json");
  const auto one = heat_map_of(study, 1);
  ASSERT_TRUE(one);
  for (unsigned jobs : {2u, 3u, 7u}) {
    const auto other = heat_map_of(study, jobs);
    ASSERT_TRUE(other);
    EXPECT_EQ(other->x, one->x);
    EXPECT_EQ(other->y, one->y);
    ASSERT_EQ(other->best.size(), one->best.size());
    for (std::size_t i = 0; i < one->best.size(); ++i) {
      EXPECT_TRUE(other->best[i] == one->best[i] ||
                  (std::isnan(other->best[i]) && std::isnan(one->best[i])))
          << "jobs " << jobs << " cell " << i;
    }
  }
}

}  // namespace
}  // namespace drivesweep
