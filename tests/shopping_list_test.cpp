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
#include "support/problems.hpp"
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

// One pack feeds every motor: a battery part that says "per_robot": 1 is counted once, while a
// part of a side without it is counted twice, in the weight budget and the shopping list alike.
// The battery axis varies (two packs), so that the grid's per-design mass is checked as well.
constexpr const char* kBatteryStudy = R"({
  "model": "physical",
  "parts": {
    "battery": [{"name": "6S 1300", "parameters": {"battery_voltage_v": 22.2,
                  "battery_resistance_ohm": 0.015}, "mass_g": 210, "per_robot": 1},
                {"name": "4S 1500", "parameters": {"battery_voltage_v": 14.8,
                  "battery_resistance_ohm": 0.012}, "mass_g": 170, "per_robot": 1}],
    "front_wheel": [{"name": "w25", "parameters": {"front_wheel_diameter_in": 2.5}, "mass_g": 60}]
  },
  "parameters": {"battery": "all", "front_wheel": "w25", "motor_resistance_ohm": 0.035,
                 "motor_no_load_current_a": 1.8},
  "constraints": {"weight": {"base_lb": 28, "max_lb": 30}},
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "output": {"top": 2}
})";

TEST(ShoppingList, ABatteryPartCarriedOnceIsCountedOnce) {
  const Study study = test::study_from(kBatteryStudy);
  const SweepResult r = test::sweep(study, true);
  ASSERT_EQ(r.candidates.size(), 2u);
  for (const Candidate& c : r.candidates) {
    const ShoppingList list = shopping_list(study, c);
    ASSERT_EQ(list.items.size(), 2u);
    const ShoppingItem& battery = list.items[0].kind == "battery" ? list.items[0] : list.items[1];
    const ShoppingItem& wheel = list.items[0].kind == "battery" ? list.items[1] : list.items[0];
    EXPECT_EQ(battery.count, 1.0);  // buy 1
    EXPECT_EQ(wheel.count, 2.0);    // one a side
    // 6S: 1 x 210 + 2 x 60 = 330 g; 4S: 1 x 170 + 2 x 60 = 290 g.
    const double parts_g = battery.name == "6S 1300" ? 330.0 : 290.0;
    EXPECT_DOUBLE_EQ(list.parts_mass_g, parts_g) << battery.name;
    EXPECT_NEAR(c.design.total_weight_lb, 28.0 + parts_g / 453.59237, 1e-12) << battery.name;
  }
  const std::string md = shopping_list_markdown(study, r, 2);
  EXPECT_NE(md.find("| battery | 6S 1300 | 1 | 210 | 210 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| front_wheel | w25 | 2 | 60 | 120 |"), std::string::npos) << md;
}

TEST(ShoppingList, ASingleBatteryPartCarriedOnceAddsItsMassOnce) {
  // The battery axis takes one part: the study's own total_weight_lb, 28 lb + 210 g.
  std::string text = kBatteryStudy;
  text.replace(text.find("\"battery\": \"all\""), 16, "\"battery\": \"6S 1300\"");
  const Study study = test::study_from(text);
  EXPECT_NEAR(study.base.total_weight_lb, 28.0 + (210.0 + 120.0) / 453.59237, 1e-12);
}

TEST(ShoppingList, PerRobotMustBeAWholeNumberFromOneAndNotOnAMotor) {
  const auto with = [](const std::string& from, const std::string& to) {
    std::string text = kBatteryStudy;
    text.replace(text.find(from), from.size(), to);
    return test::study_problems(text);
  };
  const std::string first = "\"mass_g\": 210, \"per_robot\": 1";
  EXPECT_EQ(with(first, "\"mass_g\": 210, \"per_robot\": 0"),
            std::vector<std::string>{"s.json: /parts/battery/0/per_robot = 0; must be a whole "
                                     "number from 1 to 1000"});
  EXPECT_EQ(with(first, "\"mass_g\": 210, \"per_robot\": 1.5"),
            std::vector<std::string>{"s.json: /parts/battery/0/per_robot = 1.5; must be a whole "
                                     "number from 1 to 1000"});
  EXPECT_EQ(with(first, "\"mass_g\": 210, \"per_robot\": \"one\""),
            std::vector<std::string>{"s.json: /parts/battery/0/per_robot = \"one\"; must be a "
                                     "whole number from 1 to 1000"});
  EXPECT_EQ(with("\"front_wheel\": [",
                 "\"motor\": [{\"name\": \"m\", \"parameters\": {\"motor_kv_rpm_per_volt\": "
                 "1400}, \"per_robot\": 2}], \"front_wheel\": ["),
            std::vector<std::string>{"s.json: /parts/motor/0/per_robot: a motor is counted once "
                                     "per motor (2 x motors_per_side); leave per_robot out"});
}

TEST(ShoppingList, AStudyWithoutPartsHasNone) {
  const Study study = test::study_from(R"({"parameters": {"front_pulley_teeth": [18, 20]},
      "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  EXPECT_EQ(shopping_list_markdown(study, test::sweep(study, true), 3), "");
}

}  // namespace
}  // namespace drivesweep
