// Tests of derive_constants, motion_constants and normal_loads (spec Sections 4, 5, 7, 10, 11).
// Expected values come from tests/data/reference/default-design.json or from the spec's
// equations written out here by hand; never from the code under test.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;

// Relative accuracy of a short chain of double operations (a few roundings): the code and the
// hand formula may group the same product differently.
constexpr double kFewUlps = 1e-14;

TEST(Design, DefaultsAreTheSpecTable5Parameters) {
  const nlohmann::json ref = test::reference_json("default-design.json");
  const nlohmann::json& p = ref.at("parameters");
  const Design d;
  EXPECT_EQ(d.total_weight_lb, p.at("total_weight_lb").get<double>());
  EXPECT_EQ(d.friction_coefficient, p.at("friction_coefficient").get<double>());
  EXPECT_EQ(d.motor_kv_rpm_per_volt, p.at("motor_kv_rpm_per_volt").get<double>());
  EXPECT_EQ(d.battery_voltage_v, p.at("battery_voltage_v").get<double>());
  EXPECT_EQ(d.current_limit_a, p.at("current_limit_a").get<double>());
  EXPECT_EQ(d.speed_factor, p.at("speed_factor").get<double>());
  EXPECT_EQ(d.drivetrain_efficiency, p.at("drivetrain_efficiency").get<double>());
  EXPECT_EQ(d.gearbox_reduction, p.at("gearbox_reduction").get<double>());
  EXPECT_EQ(d.front_wheel_diameter_in, p.at("front_wheel_diameter_in").get<double>());
  EXPECT_EQ(d.front_pulley_teeth, p.at("front_pulley_teeth").get<double>());
  EXPECT_EQ(d.front_motor_pulley_teeth, p.at("front_motor_pulley_teeth").get<double>());
  EXPECT_EQ(d.rear_wheel_diameter_in, p.at("rear_wheel_diameter_in").get<double>());
  EXPECT_EQ(d.rear_pulley_teeth, p.at("rear_pulley_teeth").get<double>());
  EXPECT_EQ(d.rear_motor_pulley_teeth, p.at("rear_motor_pulley_teeth").get<double>());
  // The optional inertias default to 0 (the spec's calculator) and p, q to "not given".
  EXPECT_EQ(d.front_pulley_inertia_kg_m2, 0.0);
  EXPECT_EQ(d.rear_pulley_inertia_kg_m2, 0.0);
  EXPECT_EQ(d.rotor_inertia_kg_m2, 0.0);
  EXPECT_FALSE(d.has_cog());
}

TEST(SimulationSettings, DefaultsAreExactWithTheTemplateStepAndEnd) {
  const nlohmann::json ref = test::reference_json("default-design.json");
  const SimulationSettings s;
  EXPECT_EQ(s.method, Method::exact);
  EXPECT_EQ(s.time_step_s, ref.at("simulation").at("time_step_s").get<double>());
  EXPECT_EQ(s.total_time_s, ref.at("simulation").at("total_time_s").get<double>());
}

TEST(DriveConstants, DefaultDesignReproducesReferenceConstants) {
  const nlohmann::json ref = test::reference_json("default-design.json").at("constants");
  const Design d;
  const DriveConstants c = derive_constants(d);
  const MotionConstants m = motion_constants(d, c, Axle::front);
  constexpr double kTol = 1e-9;
  EXPECT_TRUE(near_rel(c.mass_per_side_kg, ref.at("mass_per_side_kg").get<double>(), kTol));
  EXPECT_TRUE(near_rel(c.weight_per_side_n, ref.at("weight_per_side_n").get<double>(), kTol));
  EXPECT_TRUE(
      near_rel(c.torque_constant_nm_per_a, ref.at("torque_constant_nm_per_a").get<double>(), kTol));
  EXPECT_TRUE(near_rel(c.no_load_speed_rad_s, ref.at("no_load_speed_rad_s").get<double>(), kTol));
  EXPECT_TRUE(near_rel(m.inertia_eq_kg_m2, ref.at("inertia_eq_kg_m2").get<double>(), kTol));
}

TEST(DriveConstants, EveryConstantFollowsTheSpecEquationsByHand) {
  // A design with no two values alike, so a swapped input would show.
  Design d;
  d.total_weight_lb = 12.5;
  d.friction_coefficient = 0.9;
  d.motor_kv_rpm_per_volt = 1750.0;
  d.battery_voltage_v = 14.8;
  d.current_limit_a = 45.0;
  d.speed_factor = 0.9;
  d.drivetrain_efficiency = 0.75;
  d.gearbox_reduction = 14.0;
  d.front_wheel_diameter_in = 2.25;
  d.front_pulley_teeth = 24.0;
  d.front_motor_pulley_teeth = 18.0;
  d.rear_wheel_diameter_in = 3.0;
  d.rear_pulley_teeth = 36.0;
  d.rear_motor_pulley_teeth = 20.0;
  const DriveConstants c = derive_constants(d);

  const double m = 12.5 / 2.0 * kLb;                           // (60)
  const double mg = m * kG;                                    // (61)
  const double r_fw = 2.25 / 2.0 * kIn;                        // (62)
  const double r_bw = 3.0 / 2.0 * kIn;                         // (62)
  const double ratio_f = 24.0 / 18.0;                          // (63)
  const double ratio_b = 36.0 / 20.0;                          // (63)
  const double k_front = r_fw / (14.0 * ratio_f);              // (64)
  const double k_rear = r_bw / (14.0 * ratio_b);               // Section 10
  const double kt = 60.0 / (2.0 * kPi * 1750.0);               // (65)
  const double w_nl = 1750.0 * 14.8 * 0.9 * 2.0 * kPi / 60.0;  // (66)
  const double tau0 = 45.0 * kt * 0.75;                        // (67)

  EXPECT_TRUE(near_rel(c.mass_per_side_kg, m, kFewUlps));
  EXPECT_TRUE(near_rel(c.weight_per_side_n, mg, kFewUlps));
  EXPECT_TRUE(near_rel(c.front_wheel_radius_m, r_fw, kFewUlps));
  EXPECT_TRUE(near_rel(c.rear_wheel_radius_m, r_bw, kFewUlps));
  EXPECT_TRUE(near_rel(c.front_speed_ratio, ratio_f, kFewUlps));
  EXPECT_TRUE(near_rel(c.rear_speed_ratio, ratio_b, kFewUlps));
  EXPECT_TRUE(near_rel(c.k_sys_front_m_per_rad, k_front, kFewUlps));
  EXPECT_TRUE(near_rel(c.k_sys_rear_m_per_rad, k_rear, kFewUlps));
  EXPECT_TRUE(near_rel(c.torque_constant_nm_per_a, kt, kFewUlps));
  EXPECT_TRUE(near_rel(c.no_load_speed_rad_s, w_nl, kFewUlps));
  EXPECT_TRUE(near_rel(c.stall_torque_nm, tau0, kFewUlps));
  EXPECT_EQ(c.extra_inertia_kg_m2, 0.0);

  const MotionConstants front = motion_constants(d, c, Axle::front);
  EXPECT_TRUE(near_rel(front.k_sys_m_per_rad, k_front, kFewUlps));
  EXPECT_TRUE(near_rel(front.stall_torque_nm, tau0, kFewUlps));
  EXPECT_TRUE(near_rel(front.no_load_speed_rad_s, w_nl, kFewUlps));
  EXPECT_TRUE(near_rel(front.traction_limit_torque_nm, 0.9 * mg * k_front, kFewUlps));  // (68)
  EXPECT_TRUE(near_rel(front.inertia_eq_kg_m2, m * k_front * k_front, kFewUlps));       // (69)
}

TEST(DriveConstants, RearAxleMotionConstantsUseRearSystemConstant) {
  Design d;
  d.rear_pulley_teeth = 26.0;  // the reference's mismatched example: K_rear != K_front
  const DriveConstants c = derive_constants(d);
  const MotionConstants rear = motion_constants(d, c, Axle::rear);
  const double m = 30.0 / 2.0 * kLb;
  const double k_rear = (3.5 / 2.0 * kIn) / (19.0 * (26.0 / 30.0));
  EXPECT_TRUE(near_rel(rear.k_sys_m_per_rad, k_rear, kFewUlps));
  EXPECT_TRUE(near_rel(rear.traction_limit_torque_nm, 1.0 * m * kG * k_rear, kFewUlps));
  EXPECT_TRUE(near_rel(rear.inertia_eq_kg_m2, m * k_rear * k_rear, kFewUlps));
  // tau_0 and omega_NL are motor properties: the same on either axle.
  const MotionConstants front = motion_constants(d, c, Axle::front);
  EXPECT_EQ(rear.stall_torque_nm, front.stall_torque_nm);
  EXPECT_EQ(rear.no_load_speed_rad_s, front.no_load_speed_rad_s);
}

TEST(DriveConstants, MismatchedExampleReproducesReferenceSystemConstants) {
  const nlohmann::json ref = test::reference_json("default-design.json").at("mismatched_example");
  Design d;
  d.rear_pulley_teeth = ref.at("change").at("rear_pulley_teeth").get<double>();
  const DriveConstants c = derive_constants(d);
  EXPECT_TRUE(
      near_rel(c.k_sys_front_m_per_rad, ref.at("k_sys_front_m_per_rad").get<double>(), 1e-9));
  EXPECT_TRUE(near_rel(c.k_sys_rear_m_per_rad, ref.at("k_sys_rear_m_per_rad").get<double>(), 1e-9));
}

TEST(DriveConstants, PulleyAndRotorInertiaReflectWithTheGearboxCorrection) {
  // Footnote 2: the pulleys turn at omega_m / (G R), so I_eq = m K^2 + I_fp / (G R_f)^2 +
  // I_rp / (G R_b)^2 + I_m, not the notes' I_fp / R_f^2 (which lacks G).
  Design d;
  d.front_pulley_inertia_kg_m2 = 5e-4;
  d.rear_pulley_inertia_kg_m2 = 7e-4;
  d.rotor_inertia_kg_m2 = 1e-5;
  const DriveConstants c = derive_constants(d);
  const double m = 30.0 / 2.0 * kLb;
  const double g_rf = 19.0 * (20.0 / 30.0);
  const double g_rb = 19.0 * (28.0 / 30.0);
  const double k_front = (2.5 / 2.0 * kIn) / g_rf;
  const double extra = 5e-4 / (g_rf * g_rf) + 7e-4 / (g_rb * g_rb) + 1e-5;
  EXPECT_TRUE(near_rel(c.extra_inertia_kg_m2, extra, kFewUlps));
  const MotionConstants mc = motion_constants(d, c, Axle::front);
  EXPECT_TRUE(near_rel(mc.inertia_eq_kg_m2, m * k_front * k_front + extra, kFewUlps));
  // The traction limit does not depend on the inertias.
  EXPECT_TRUE(near_rel(mc.traction_limit_torque_nm, m * kG * k_front, kFewUlps));
}

TEST(DriveConstants, EachInertiaTermReflectsOnItsOwn) {
  const double g_rf = 19.0 * (20.0 / 30.0);
  const double g_rb = 19.0 * (28.0 / 30.0);
  Design front;
  front.front_pulley_inertia_kg_m2 = 3e-4;
  EXPECT_TRUE(
      near_rel(derive_constants(front).extra_inertia_kg_m2, 3e-4 / (g_rf * g_rf), kFewUlps));
  Design rear;
  rear.rear_pulley_inertia_kg_m2 = 3e-4;
  EXPECT_TRUE(near_rel(derive_constants(rear).extra_inertia_kg_m2, 3e-4 / (g_rb * g_rb), kFewUlps));
  Design rotor;
  rotor.rotor_inertia_kg_m2 = 2e-6;  // the rotor turns at omega_m: no reflection
  EXPECT_TRUE(near_rel(derive_constants(rotor).extra_inertia_kg_m2, 2e-6, kFewUlps));
}

TEST(NormalLoads, FollowTheMomentBalanceAndSumToTheSideWeight) {
  Design d;
  d.cog_from_rear_contact_in = 3.0;  // p
  d.cog_to_front_contact_in = 5.0;   // q
  const DriveConstants c = derive_constants(d);
  const NormalLoads n = normal_loads(d, c);
  const double mg = 30.0 / 2.0 * kLb * kG;
  EXPECT_TRUE(near_rel(n.front_n, mg * (3.0 / (3.0 + 5.0)), kFewUlps));       // (31)
  EXPECT_TRUE(near_rel(n.rear_n, mg * (1.0 - 3.0 / (3.0 + 5.0)), kFewUlps));  // (33)
  EXPECT_TRUE(near_rel(n.front_n + n.rear_n, mg, kFewUlps));                  // (55)
}

TEST(NormalLoads, CentreOfGravityOverOneContactPutsAllWeightOnIt) {
  const double mg = 30.0 / 2.0 * kLb * kG;
  Design over_rear;
  over_rear.cog_from_rear_contact_in = 0.0;
  over_rear.cog_to_front_contact_in = 6.0;
  const NormalLoads a = normal_loads(over_rear, derive_constants(over_rear));
  EXPECT_EQ(a.front_n, 0.0);
  EXPECT_TRUE(near_rel(a.rear_n, mg, kFewUlps));
  Design over_front;
  over_front.cog_from_rear_contact_in = 6.0;
  over_front.cog_to_front_contact_in = 0.0;
  const NormalLoads b = normal_loads(over_front, derive_constants(over_front));
  EXPECT_TRUE(near_rel(b.front_n, mg, kFewUlps));
  EXPECT_NEAR(b.rear_n, 0.0, kFewUlps * mg);
}

TEST(NormalLoads, SplitDependsOnlyOnTheRatioOfPAndQ) {
  Design d;
  d.cog_from_rear_contact_in = 1.5;
  d.cog_to_front_contact_in = 4.5;
  Design scaled = d;
  scaled.cog_from_rear_contact_in = 3.0;
  scaled.cog_to_front_contact_in = 9.0;
  const NormalLoads a = normal_loads(d, derive_constants(d));
  const NormalLoads b = normal_loads(scaled, derive_constants(scaled));
  const double mg = 30.0 / 2.0 * kLb * kG;
  EXPECT_TRUE(near_rel(a.front_n, mg / 4.0, kFewUlps));
  EXPECT_TRUE(near_rel(a.rear_n, mg * 3.0 / 4.0, kFewUlps));
  EXPECT_TRUE(near_rel(b.front_n, a.front_n, kFewUlps));
  EXPECT_TRUE(near_rel(b.rear_n, a.rear_n, kFewUlps));
}

}  // namespace
}  // namespace drivesweep
