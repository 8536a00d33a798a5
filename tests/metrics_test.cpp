// Tests of compute_metrics and the metric table. Expected values come from
// tests/data/reference/default-design.json, the reference Euler CSV, or the spec's equations
// written out here by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRefTol = 1e-9;

TEST(Metrics, DefaultDesignReproducesEveryReferenceMetricFor16Feet) {
  const nlohmann::json ref =
      test::reference_json("default-design.json").at("metrics_for_distance_16_ft");
  const Metrics m = compute_metrics(Design{}, SimulationSettings{}, 16 * kFt);
  std::size_t checked = 0;
  for (const auto& [name, value] : ref.items()) {
    const std::optional<Metric> metric = parse_metric(name);
    ASSERT_TRUE(metric.has_value()) << "unknown metric in the reference: " << name;
    const double got = m[*metric];
    if (value.is_boolean()) {
      EXPECT_TRUE(info(*metric).is_boolean) << name;
      EXPECT_EQ(got, value.get<bool>() ? 1.0 : 0.0) << name;
    } else if (name == "wheel_speed_mismatch_percent") {
      // The synced design's mismatch is round-off (1.7e-14 %): compare absolutely.
      EXPECT_NEAR(got, value.get<double>(), 1e-9) << name;
    } else {
      EXPECT_TRUE(near_rel(got, value.get<double>(), kRefTol)) << name;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 14u);
}

TEST(Metrics, DefaultDesignReproducesReferenceTimesToDistance) {
  const nlohmann::json ref = test::reference_json("default-design.json").at("time_to_distance_s");
  for (const auto& [key, feet] :
       {std::pair{"8_ft", 8.0}, std::pair{"16_ft", 16.0}, std::pair{"24_ft", 24.0}}) {
    const Metrics m = compute_metrics(Design{}, SimulationSettings{}, feet * kFt);
    EXPECT_TRUE(near_rel(m[Metric::time_to_distance_s], ref.at(key).get<double>(), kRefTol)) << key;
  }
}

TEST(Metrics, MismatchedExampleReproducesReference) {
  const nlohmann::json ref = test::reference_json("default-design.json").at("mismatched_example");
  Design d;
  d.rear_pulley_teeth = ref.at("change").at("rear_pulley_teeth").get<double>();
  const Metrics m = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  EXPECT_TRUE(near_rel(m[Metric::k_sys_front_m_per_rad],
                       ref.at("k_sys_front_m_per_rad").get<double>(), kRefTol));
  EXPECT_TRUE(near_rel(m[Metric::k_sys_rear_m_per_rad],
                       ref.at("k_sys_rear_m_per_rad").get<double>(), kRefTol));
  EXPECT_TRUE(near_rel(m[Metric::wheel_speed_mismatch_percent],
                       ref.at("wheel_speed_mismatch_percent").get<double>(), kRefTol));
}

TEST(Metrics, MismatchedDesignSimulatesWithTheFrontSystemConstant) {
  // Section 10: the calculator simulates with K_front. Changing only the rear pulley leaves
  // every front-axle motion metric as it was.
  Design d;
  d.rear_pulley_teeth = 26.0;
  const Metrics synced = compute_metrics(Design{}, SimulationSettings{}, 16 * kFt);
  const Metrics mismatched = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  for (Metric k : {Metric::top_speed_mph, Metric::traction_limit_torque_nm,
                   Metric::time_to_distance_s, Metric::speed_at_end_mph, Metric::max_accel_g}) {
    EXPECT_EQ(mismatched[k], synced[k]) << to_string(k);
  }
}

TEST(Metrics, RearAxleMotionMetricsUseTheRearSystemConstant) {
  Design d;
  d.rear_pulley_teeth = 26.0;
  const Metrics m = compute_metrics(d, SimulationSettings{}, 16 * kFt, Axle::rear);
  const double k_rear = (3.5 / 2.0 * kIn) / (19.0 * 26.0 / 30.0);
  const double w_nl = 1400.0 * 22.2 * 0.85 * 2.0 * kPi / 60.0;
  const double mg = 30.0 / 2.0 * kLb * kG;
  EXPECT_TRUE(near_rel(m[Metric::top_speed_mph], k_rear * w_nl / kMph, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::traction_limit_torque_nm], mg * k_rear, 1e-14));
}

TEST(Metrics, TopSpeedIsSystemConstantTimesNoLoadSpeed) {
  // v_top = K_sys omega_NL (eq. 72), in mph with the exact 0.44704 m/s per mph.
  const double k = (2.5 / 2.0 * kIn) / (19.0 * 20.0 / 30.0);
  const double w_nl = 1400.0 * 22.2 * 0.85 * 2.0 * kPi / 60.0;
  const Metrics m = compute_metrics(Design{}, SimulationSettings{}, 16 * kFt);
  EXPECT_TRUE(near_rel(m[Metric::top_speed_mph], k * w_nl / kMph, 1e-14));
  // After 5 s (~18 time constants) the speed is at top speed to ~1e-8.
  EXPECT_TRUE(near_rel(m[Metric::speed_at_end_mph], k * w_nl / kMph, 1e-7));
  EXPECT_LT(m[Metric::speed_at_end_mph], m[Metric::top_speed_mph]);
}

TEST(Metrics, TractionMetricsFollowTheirDefinitionsByHand) {
  Design d;
  d.current_limit_a = 50.0;
  d.friction_coefficient = 0.8;
  const double m_side = 30.0 / 2.0 * kLb;
  const double k = (2.5 / 2.0 * kIn) / (19.0 * 20.0 / 30.0);
  const double kt = 60.0 / (2.0 * kPi * 1400.0);
  const double tau0 = 50.0 * kt * 0.8;
  const double tau_limit = 0.8 * m_side * kG * k;
  const Metrics m = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  EXPECT_TRUE(near_rel(m[Metric::stall_torque_nm], tau0, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::traction_limit_torque_nm], tau_limit, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::traction_ratio], tau0 / tau_limit, 1e-14));
  EXPECT_EQ(m[Metric::traction_limited_at_stall], 1.0);
  EXPECT_TRUE(near_rel(m[Metric::pushing_force_robot_n], 2.0 * tau_limit / k, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::max_accel_g], 0.8, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::traction_current_limit_a], tau_limit / (kt * 0.8), 1e-14));
}

TEST(Metrics, BelowTractionLimitPushingForceIsTheStallForce) {
  Design d;
  d.current_limit_a = 20.0;
  const double m_side = 30.0 / 2.0 * kLb;
  const double k = (2.5 / 2.0 * kIn) / (19.0 * 20.0 / 30.0);
  const double tau0 = 20.0 * 60.0 / (2.0 * kPi * 1400.0) * 0.8;
  const Metrics m = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  EXPECT_EQ(m[Metric::traction_limited_at_stall], 0.0);
  EXPECT_LT(m[Metric::traction_ratio], 1.0);
  EXPECT_TRUE(near_rel(m[Metric::pushing_force_robot_n], 2.0 * tau0 / k, 1e-14));
  EXPECT_TRUE(near_rel(m[Metric::max_accel_g], tau0 * k / (m_side * k * k) / kG, 1e-14));
  EXPECT_EQ(m[Metric::traction_limited_time_s], 0.0);
}

TEST(Metrics, BeetleweightStillAcceleratesAtMuG) {
  // I_eq ~ 1.5e-6 kg m^2, below the calculator's 1e-5 guard, which the model does not apply.
  Design d;
  d.total_weight_lb = 3.0;
  d.front_wheel_diameter_in = 1.5;
  d.rear_wheel_diameter_in = 1.5;
  d.rear_pulley_teeth = 20.0;
  const Metrics m = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  EXPECT_TRUE(near_rel(m[Metric::max_accel_g], 1.0, 1e-14));
  EXPECT_GT(m[Metric::traction_limited_time_s], 0.0);
}

TEST(Metrics, ExtraInertiaSlowsAndLowersMaxAcceleration) {
  Design d;
  d.front_pulley_inertia_kg_m2 = 5e-4;
  d.rear_pulley_inertia_kg_m2 = 5e-4;
  d.rotor_inertia_kg_m2 = 1e-5;
  const Metrics base = compute_metrics(Design{}, SimulationSettings{}, 16 * kFt);
  const Metrics slow = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  EXPECT_GT(slow[Metric::time_to_distance_s], base[Metric::time_to_distance_s]);
  EXPECT_LE(slow[Metric::speed_at_end_mph], base[Metric::speed_at_end_mph]);
  // a_max = tau_limit K / I_eq with I_eq = m K^2 + I_fp/(G R_f)^2 + I_rp/(G R_b)^2 + I_m.
  const double m_side = 30.0 / 2.0 * kLb;
  const double gr_f = 19.0 * 20.0 / 30.0, gr_b = 19.0 * 28.0 / 30.0;
  const double k = (2.5 / 2.0 * kIn) / gr_f;
  const double inertia = m_side * k * k + 5e-4 / (gr_f * gr_f) + 5e-4 / (gr_b * gr_b) + 1e-5;
  EXPECT_TRUE(near_rel(slow[Metric::max_accel_g], m_side * kG * k * k / inertia / kG, 1e-14));
  // The inertia does not change the static quantities.
  EXPECT_EQ(slow[Metric::top_speed_mph], base[Metric::top_speed_mph]);
  EXPECT_EQ(slow[Metric::pushing_force_robot_n], base[Metric::pushing_force_robot_n]);
}

TEST(Metrics, ZeroCurrentLimitNeverReachesTheDistance) {
  Design d;
  d.current_limit_a = 0.0;
  for (Method method : {Method::exact, Method::euler}) {
    SimulationSettings s;
    s.method = method;
    const Metrics m = compute_metrics(d, s, 16 * kFt);
    EXPECT_EQ(m[Metric::time_to_distance_s], kInf) << to_string(method);
    EXPECT_EQ(m[Metric::pushing_force_robot_n], 0.0) << to_string(method);
    EXPECT_EQ(m[Metric::speed_at_end_mph], 0.0) << to_string(method);
    EXPECT_EQ(m[Metric::stall_torque_nm], 0.0) << to_string(method);
    EXPECT_EQ(m[Metric::max_accel_g], 0.0) << to_string(method);
    EXPECT_EQ(m[Metric::traction_limited_at_stall], 0.0) << to_string(method);
    EXPECT_EQ(m[Metric::traction_limited_time_s], 0.0) << to_string(method);
    for (const MetricInfo& mi : metric_table()) {
      if (mi.metric == Metric::front_normal_load_n || mi.metric == Metric::rear_normal_load_n) {
        continue;  // NaN by design without p and q
      }
      // The physical model's metrics are NaN (null) in the spec model.
      EXPECT_EQ(std::isnan(m[mi.metric]), !computes(DriveModel::spec, mi.metric)) << mi.name;
    }
  }
}

TEST(Metrics, DistanceReachedOnlyAfterTotalTimeIsInfinite) {
  SimulationSettings s;
  s.total_time_s = 1.0;  // 16 ft takes ~1.10 s
  EXPECT_EQ(compute_metrics(Design{}, s, 16 * kFt)[Metric::time_to_distance_s], kInf);
  s.method = Method::euler;
  EXPECT_EQ(compute_metrics(Design{}, s, 16 * kFt)[Metric::time_to_distance_s], kInf);
}

TEST(Metrics, NoDistanceGivesNaNTime) {
  const Metrics m = compute_metrics(Design{}, SimulationSettings{}, std::nullopt);
  EXPECT_TRUE(std::isnan(m[Metric::time_to_distance_s]));
  EXPECT_FALSE(std::isnan(m[Metric::speed_at_end_mph]));
}

TEST(Metrics, EulerMethodSpeedAtEndIsTheLastReferenceRow) {
  // Last row of default-design-euler-dt0.02.csv: t = 5, v = 6.934416729 m/s (10 digits).
  SimulationSettings s;
  s.method = Method::euler;
  const Metrics m = compute_metrics(Design{}, s, 16 * kFt);
  EXPECT_TRUE(near_rel(m[Metric::speed_at_end_mph], 6.934416729 / kMph, 1e-9));
  // Euler's time is within a first-order error of the exact one (~1e-2 s at dt = 0.02).
  const double exact = test::reference_json("default-design.json")
                           .at("time_to_distance_s")
                           .at("16_ft")
                           .get<double>();
  EXPECT_NEAR(m[Metric::time_to_distance_s], exact, 0.05);
}

TEST(Metrics, NormalLoadsNeedPAndQ) {
  const Metrics without = compute_metrics(Design{}, SimulationSettings{}, 16 * kFt);
  EXPECT_TRUE(std::isnan(without[Metric::front_normal_load_n]));
  EXPECT_TRUE(std::isnan(without[Metric::rear_normal_load_n]));
  Design d;
  d.cog_from_rear_contact_in = 2.0;
  d.cog_to_front_contact_in = 6.0;
  const Metrics m = compute_metrics(d, SimulationSettings{}, 16 * kFt);
  const double mg = 30.0 / 2.0 * kLb * kG;
  EXPECT_TRUE(near_rel(m[Metric::front_normal_load_n], mg * 2.0 / 8.0, 1e-14));         // (31)
  EXPECT_TRUE(near_rel(m[Metric::rear_normal_load_n], mg * (1.0 - 2.0 / 8.0), 1e-14));  // (33)
  EXPECT_TRUE(near_rel(m[Metric::front_normal_load_n] + m[Metric::rear_normal_load_n], mg, 1e-14));
}

TEST(MetricTable, NamesAreTheProductVocabularyInOrder) {
  // the metrics' names, in the enum's order.
  constexpr std::string_view kNames[] = {
      "k_sys_front_m_per_rad", "k_sys_rear_m_per_rad", "wheel_speed_mismatch_percent",
      "top_speed_mph", "stall_torque_nm", "traction_limit_torque_nm", "traction_ratio",
      "traction_limited_at_stall", "pushing_force_robot_n", "max_accel_g",
      "traction_limited_time_s", "traction_current_limit_a", "time_to_distance_s",
      "speed_at_end_mph", "front_normal_load_n", "rear_normal_load_n",
      // docs/physical-model.md's
      "peak_battery_current_a", "min_battery_voltage_v", "sprint_charge_mah", "sprint_energy_j",
      "sprint_motor_heat_j", "sprint_temperature_rise_k",
      // the belts constraint's (docs/study-format.md)
      "front_belt_teeth", "rear_belt_teeth", "front_belt_center_error_in",
      "rear_belt_center_error_in",
      // the match model's (docs/match-model.md): the push and the pivot turn, then the match
      "push_phase_current_a", "push_battery_current_a", "push_time_to_winding_limit_s",
      "turn_force_ratio", "pivot_turn_rate_deg_per_s", "pivot_180_time_s",
      "match_peak_winding_temperature_c", "match_end_winding_temperature_c",
      "match_end_case_temperature_c", "match_charge_mah", "match_energy_j",
      "match_battery_used_fraction", "match_sprints", "match_last_sprint_time_s",
      "match_winding_limit_time_s"};
  ASSERT_EQ(metric_table().size(), kMetricCount);
  ASSERT_EQ(std::size(kNames), kMetricCount);
  for (std::size_t i = 0; i < kMetricCount; ++i) {
    const MetricInfo& mi = metric_table()[i];
    EXPECT_EQ(static_cast<std::size_t>(mi.metric), i);
    EXPECT_EQ(mi.name, kNames[i]);
    EXPECT_EQ(to_string(mi.metric), kNames[i]);
    EXPECT_EQ(parse_metric(kNames[i]), mi.metric);
    EXPECT_FALSE(mi.label.empty());
    EXPECT_EQ(mi.is_boolean, mi.metric == Metric::traction_limited_at_stall) << mi.name;
    // The belt metrics come from the belts constraint, not from either model; the match
    // model's from the physical model, after them.
    const bool belt = i >= kFirstBeltMetric && i < kFirstMatchModelMetric;
    EXPECT_EQ(is_belt_metric(mi.metric), belt) << mi.name;
    EXPECT_EQ(is_match_model_metric(mi.metric), i >= kFirstMatchModelMetric) << mi.name;
    EXPECT_EQ(is_match_metric(mi.metric), std::string_view(mi.name).starts_with("match_"))
        << mi.name;
    EXPECT_EQ(computes(DriveModel::spec, mi.metric), i < kSpecMetricCount) << mi.name;
    EXPECT_EQ(computes(DriveModel::physical, mi.metric), !belt) << mi.name;
  }
  EXPECT_FALSE(parse_metric("top_speed").has_value());
  EXPECT_FALSE(parse_metric("").has_value());
}

}  // namespace
}  // namespace drivesweep
