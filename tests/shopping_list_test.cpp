// The shopping list: the spec's design built from one part of each kind, its counts per robot,
// masses, belts and mass total against a hand calculation written out here.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "drivesweep/report/shopping_list.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/brute_force.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

// The spec's design (Table 5: 19:1, 1400 rpm/V, 2.5 / 3.5 in wheels, 20 / 28 teeth on 30-tooth
// motor pulleys) as parts, HTD 5 mm belts 3.0 in (front) and 3.5 in (rear) from the motor shaft.
constexpr const char* kStudy = R"({
  "parts": {
    "gearbox": [{"name": "Magnum 19:1", "parameters": {"gearbox_reduction": 19}, "mass_g": 250,
                 "source": "Repeat Robotics", "notes": "the spec's"}],
    "motor": [{"name": "Repeat 3536", "parameters": {"motor_kv_rpm_per_volt": 1400}, "mass_g": 200}],
    "front_wheel": [{"name": "w25", "parameters": {"front_wheel_diameter_in": 2.5}, "mass_g": 60}],
    "rear_wheel": [{"name": "w35", "parameters": {"rear_wheel_diameter_in": 3.5}, "mass_g": 100}],
    "front_pulley": [{"name": "20T", "parameters": {"front_pulley_teeth": 20}, "mass_g": 20}],
    "rear_pulley": [{"name": "28T", "parameters": {"rear_pulley_teeth": 28}}]
  },
  "parameters": {"gearbox": "all", "motor": "Repeat 3536", "front_wheel": "all",
                 "rear_wheel": "all", "front_pulley": "all", "rear_pulley": ["28T"]},
  "constraints": {
    "belts": {
      "front": {"pitch_mm": 5, "center_distance_in": 3.0, "tolerance_in": 0.05,
                "lengths_teeth": [50, 54, 56, 60, 65]},
      "rear": {"pitch_mm": 5, "center_distance_in": 3.5, "tolerance_in": 0.05,
               "lengths_teeth": [50, 54, 56, 60, 65]}
    },
    "weight": {"base_lb": 26.5, "max_lb": 30}
  },
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}
})";

// The open belt's length in teeth over pulleys of t_big and t_small teeth, c_in apart.
double belt_teeth(double t_big, double t_small, double c_in) {
  const double p = 5.0, c = c_in * 25.4;
  const double big = t_big * p / (2 * std::numbers::pi),
               small = t_small * p / (2 * std::numbers::pi);
  const double l = 2 * std::sqrt(c * c - (big - small) * (big - small)) +
                   std::numbers::pi * (big + small) +
                   2 * (big - small) * std::asin((big - small) / c);
  return l / p;
}

TEST(ShoppingList, CountsMassesBeltsAndTotalAgainstAHandCalculation) {
  const Study study = test::study_from(kStudy);
  const SweepResult r = test::sweep(study, true);
  ASSERT_EQ(r.candidates.size(), 1u);
  const ShoppingList list = shopping_list(study, r.candidates.front());
  ASSERT_EQ(list.items.size(), 8u);  // six parts (results' column order) and two belts
  // Parameter-table order of the kinds' parameters: motor (Kv) first, then the gearbox, the front
  // wheel, its pulley, the rear wheel and its pulley.
  const char* kinds[] = {"motor",      "gearbox",     "front_wheel", "front_pulley",
                         "rear_wheel", "rear_pulley", "front belt",  "rear belt"};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(list.items[i].kind, kinds[i]);
    EXPECT_EQ(list.items[i].count, 2.0);  // one a side; the motor one per motor of a side
  }
  EXPECT_EQ(list.items[0].name, "Repeat 3536");
  EXPECT_EQ(list.items[1].source, "Repeat Robotics");
  EXPECT_EQ(list.items[1].notes, "the spec's");
  EXPECT_FALSE(list.items[5].mass_each_g.has_value());  // 28T gives no mass_g
  // Parts: 2 x 200 + 2 x 250 + 2 x 60 + 2 x 20 + 2 x 100 + 2 x 0 = 1260 g.
  EXPECT_DOUBLE_EQ(list.parts_mass_g, 1260.0);
  // The robot: 26.5 lb + 1260 g / 453.59237 g/lb = 29.277824... lb.
  EXPECT_NEAR(list.total_weight_lb, 26.5 + 1260.0 / 453.59237, 1e-12);
  // The belts: the stock length nearest the exact open-belt length (55.65 and 64.57 teeth).
  const double front = belt_teeth(30, 20, 3.0), rear = belt_teeth(30, 28, 3.5);
  EXPECT_NEAR(front, 55.65, 0.01);
  EXPECT_NEAR(rear, 64.57, 0.01);
  EXPECT_EQ(list.items[6].name, "5 mm pitch, 56 teeth (280 mm)");
  EXPECT_EQ(list.items[7].name, "5 mm pitch, 65 teeth (325 mm)");

  const std::string md = shopping_list_markdown(study, r, 3);
  EXPECT_NE(md.find("## Shopping list"), std::string::npos);
  EXPECT_NE(md.find("### Rank 1"), std::string::npos);
  EXPECT_EQ(md.find("### Rank 2"), std::string::npos);  // one design
  EXPECT_NE(md.find("| motor | Repeat 3536 | 2 | 200 | 400 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Parts: 1260 g; the robot: 29.2778 lb"), std::string::npos) << md;
}

TEST(ShoppingList, AStudyWithoutPartsHasNone) {
  const Study study = test::study_from(R"({"parameters": {"front_pulley_teeth": [18, 20]},
      "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  EXPECT_EQ(shopping_list_markdown(study, test::sweep(study, true), 3), "");
}

}  // namespace
}  // namespace drivesweep
