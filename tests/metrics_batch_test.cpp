// Tests of compute_metrics_batch and compute_scenario_metrics_batch against the plain path they
// must reproduce bit for bit: compute_metrics called design by design (ExactMotion on the general
// piecewise curve). Each build of the lanes' kernel is a test parameter; one the CPU cannot run
// is reported skipped. Every batch of designs is also computed as one design's scenarios: the
// first design with every field set per lane to the lane's design's.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

constexpr double kDistance16Ft = 16.0 * units::kMetresPerFoot;

std::string kernel_name(LaneKernel kernel) {
  switch (kernel) {
    case LaneKernel::baseline:
      return "baseline";
    case LaneKernel::avx2:
      return "avx2";
    case LaneKernel::avx512:
      return "avx512";
  }
  return "unknown";
}

// Each build of the lanes' kernel, skipped where this CPU cannot run it.
class LaneKernelBatch : public ::testing::TestWithParam<LaneKernel> {
 protected:
  void SetUp() override {
    const std::vector<LaneKernel> supported = supported_lane_kernels();
    if (std::find(supported.begin(), supported.end(), GetParam()) == supported.end()) {
      GTEST_SKIP() << "this CPU does not run the " << kernel_name(GetParam()) << " kernel";
    }
  }

  // Every metric of every design, compared as bits (NaN equals NaN, 0 differs from -0).
  void expect_batch_equals_plain(const std::vector<Design>& designs, const SimulationSettings& s,
                                 std::optional<double> distance, Axle axle = Axle::front) const {
    for (std::size_t begin = 0; begin < designs.size(); begin += kBatchLanes) {
      const std::size_t n = std::min(kBatchLanes, designs.size() - begin);
      std::vector<Metrics> batch(n);
      compute_metrics_batch(std::span(designs).subspan(begin, n), s, distance, batch, axle,
                            GetParam());
      const MetricColumns columns =
          as_scenarios(std::span(designs).subspan(begin, n), s, distance, axle, all_fields());
      const MetricColumns design_columns =
          as_scenario_lanes(std::span(designs).subspan(begin, n), s, distance, axle);
      for (std::size_t i = 0; i < n; ++i) {
        const Metrics plain = compute_metrics(designs[begin + i], s, distance, axle);
        for (const MetricInfo& info : metric_table()) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(batch[i][info.metric]),
                    std::bit_cast<std::uint64_t>(plain[info.metric]))
              << "design " << begin + i << ", " << info.name << ": batch " << batch[i][info.metric]
              << ", plain " << plain[info.metric];
          ASSERT_EQ(std::bit_cast<std::uint64_t>(columns.at(info.metric, i)),
                    std::bit_cast<std::uint64_t>(plain[info.metric]))
              << "design " << begin + i << " as a scenario, " << info.name << ": lanes "
              << columns.at(info.metric, i) << ", plain " << plain[info.metric];
          ASSERT_EQ(std::bit_cast<std::uint64_t>(design_columns.at(info.metric, i)),
                    std::bit_cast<std::uint64_t>(plain[info.metric]))
              << "design " << begin + i << " in scenario lanes, " << info.name << ": lanes "
              << design_columns.at(info.metric, i) << ", plain " << plain[info.metric];
        }
      }
    }
  }

  // Every field of Design, by number.
  static std::vector<std::size_t> all_fields() {
    std::vector<std::size_t> out(kDesignFieldCount);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = i;
    return out;
  }

  // The designs (1 to kBatchLanes) one per lane, in a scenario that sets no field.
  MetricColumns as_scenario_lanes(std::span<const Design> designs, const SimulationSettings& s,
                                  std::optional<double> distance, Axle axle) const {
    DesignColumns lanes;
    for (std::size_t l = 0; l < kBatchLanes; ++l) {
      lanes.set_lane(l, designs[std::min(l, designs.size() - 1)]);
    }
    const ScenarioLanes batch{&lanes, {}, {}, designs.size()};
    MetricColumns columns;
    compute_scenario_metrics_batch(batch, s, distance, columns, axle, GetParam());
    return columns;
  }

  // The designs (1 to kBatchLanes) as the scenarios of the first: `fields` set per lane to each
  // design's values (the last design's in the lanes past them).
  MetricColumns as_scenarios(std::span<const Design> designs, const SimulationSettings& s,
                             std::optional<double> distance, Axle axle,
                             const std::vector<std::size_t>& fields) const {
    std::vector<ScenarioLanes::LaneValues> values(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      for (std::size_t l = 0; l < kBatchLanes; ++l) {
        values[j][l] = design_field(designs[std::min(l, designs.size() - 1)], fields[j]);
      }
    }
    DesignColumns first;
    first.set_every_lane(designs.front());
    const ScenarioLanes batch{&first, fields, values, designs.size()};
    MetricColumns columns;
    compute_scenario_metrics_batch(batch, s, distance, columns, axle, GetParam());
    return columns;
  }
};

INSTANTIATE_TEST_SUITE_P(Kernels, LaneKernelBatch,
                         ::testing::Values(LaneKernel::baseline, LaneKernel::avx2,
                                           LaneKernel::avx512),
                         [](const ::testing::TestParamInfo<LaneKernel>& i) {
                           return kernel_name(i.param);
                         });

// Designs spread far beyond the shipped studies: every parameter the motion reads, drawn from
// ranges that reach traction-limited and motor-limited starts, distances reached in the flat
// phase, in the exponential one and never, and designs with inertias and a centre of gravity.
std::vector<Design> random_designs(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  auto teeth = [&] { return std::floor(uniform(10, 73)); };
  std::vector<Design> out;
  for (std::size_t i = 0; i < count; ++i) {
    Design d;
    d.total_weight_lb = uniform(3, 250);
    d.friction_coefficient = uniform(0.05, 2.0);
    d.motor_kv_rpm_per_volt = uniform(100, 5000);
    d.battery_voltage_v = uniform(3, 60);
    d.current_limit_a = uniform(1, 300);
    d.speed_factor = uniform(0.3, 1.0);
    d.drivetrain_efficiency = uniform(0.3, 1.0);
    d.gearbox_reduction = uniform(1, 80);
    d.front_wheel_diameter_in = uniform(0.5, 12);
    d.rear_wheel_diameter_in = uniform(0.5, 12);
    d.front_pulley_teeth = teeth();
    d.front_motor_pulley_teeth = teeth();
    d.rear_pulley_teeth = teeth();
    d.rear_motor_pulley_teeth = teeth();
    if (i % 3 == 1) {
      d.front_pulley_inertia_kg_m2 = uniform(0, 1e-4);
      d.rear_pulley_inertia_kg_m2 = uniform(0, 1e-4);
      d.rotor_inertia_kg_m2 = uniform(0, 1e-5);
    }
    if (i % 4 == 2) {
      d.cog_from_rear_contact_in = uniform(0, 10);
      d.cog_to_front_contact_in = uniform(0, 10);
    }
    out.push_back(d);
  }
  return out;
}

TEST_P(LaneKernelBatch, EqualsThePlainPathOnRandomDesigns) {
  expect_batch_equals_plain(random_designs(20'000, 1), SimulationSettings{}, kDistance16Ft);
}

TEST_P(LaneKernelBatch, EqualsThePlainPathOnTheRearAxle) {
  expect_batch_equals_plain(random_designs(5'000, 2), SimulationSettings{}, kDistance16Ft,
                            Axle::rear);
}

TEST_P(LaneKernelBatch, EqualsThePlainPathForDistancesFromTinyToUnreachable) {
  const std::vector<Design> designs = random_designs(2'000, 3);
  for (const double distance : {1e-9, 1e-3, 0.05, 1.0, 4.88, 30.0, 1e3, 1e6}) {
    SCOPED_TRACE(distance);
    expect_batch_equals_plain(designs, SimulationSettings{}, distance);
  }
}

TEST_P(LaneKernelBatch, EqualsThePlainPathForShortAndLongRuns) {
  const std::vector<Design> designs = random_designs(2'000, 4);
  for (const double total : {1e-4, 0.05, 0.5, 5.0, 60.0, 1e5}) {
    SCOPED_TRACE(total);
    expect_batch_equals_plain(designs, SimulationSettings{Method::exact, 0.02, total},
                              kDistance16Ft);
  }
}

TEST_P(LaneKernelBatch, EqualsThePlainPathWithoutADistance) {
  expect_batch_equals_plain(random_designs(2'000, 5), SimulationSettings{}, std::nullopt);
}

TEST_P(LaneKernelBatch, EqualsThePlainPathOnTheSpecsDesignAndItsNeighbours) {
  // The spec's design (Table 5), then one parameter at a time across the knee: the motor line
  // meeting the traction cap (tau_0 = tau_limit) is where the flat phase appears.
  std::vector<Design> designs(1);
  for (double amps = 1; amps <= 200; amps += 0.5) {
    Design d;
    d.current_limit_a = amps;
    designs.push_back(d);
  }
  for (double mu = 0.1; mu <= 3.0; mu += 0.01) {
    Design d;
    d.friction_coefficient = mu;
    designs.push_back(d);
  }
  expect_batch_equals_plain(designs, SimulationSettings{}, kDistance16Ft);
}

TEST_P(LaneKernelBatch, EqualsThePlainPathWithoutTorque) {
  // No current, no voltage: no torque at all, so the robot never moves (time +infinity).
  Design no_current;
  no_current.current_limit_a = 0.0;
  Design no_voltage;
  no_voltage.battery_voltage_v = 0.0;
  Design no_grip;
  no_grip.friction_coefficient = 0.0;
  expect_batch_equals_plain({no_current, no_voltage, no_grip, Design{}}, SimulationSettings{},
                            kDistance16Ft);
}

TEST_P(LaneKernelBatch, EqualsThePlainPathForEveryBatchSize) {
  const std::vector<Design> designs = random_designs(kBatchLanes, 6);
  for (std::size_t n = 1; n <= kBatchLanes; ++n) {
    SCOPED_TRACE(n);
    expect_batch_equals_plain(
        std::vector<Design>(designs.begin(), designs.begin() + static_cast<std::ptrdiff_t>(n)),
        SimulationSettings{}, kDistance16Ft);
  }
}

TEST(MetricsBatch, TheBaselineKernelRunsEverywhereAndTheFastestIsChosen) {
  const std::vector<LaneKernel> kernels = supported_lane_kernels();
  ASSERT_FALSE(kernels.empty());
  EXPECT_EQ(kernels.front(), LaneKernel::baseline);
  EXPECT_EQ(fastest_lane_kernel(), kernels.back());
}

TEST(MetricsBatch, DesignFieldsAreNumberedInTheirOrder) {
  EXPECT_EQ(design_field_index(&Design::total_weight_lb), 0u);
  EXPECT_EQ(design_field_index(&Design::drivetrain_efficiency), 6u);
  EXPECT_EQ(design_field_index(&Design::cog_to_front_contact_in), 18u);
  EXPECT_EQ(design_field_index(&Design::motor_heat_capacity_j_per_k), 25u);
  EXPECT_EQ(design_field_index(&Design::yaw_inertia_kg_m2), kDesignFieldCount - 1);
  Design d;
  set_design_field(d, 1, 0.625);
  EXPECT_EQ(d.friction_coefficient, 0.625);
  EXPECT_EQ(design_field(d, 7), 19.0);  // the spec's gearbox reduction
}

// A design in scenarios that set a few of its fields, as a robust study's are: the friction
// coefficient and the efficiency, or the pack's resistance and the weight, lane by lane.
TEST_P(LaneKernelBatch, ScenariosOfOneDesignEqualThePlainPath) {
  const std::vector<std::size_t> friction_and_efficiency{
      design_field_index(&Design::friction_coefficient),
      design_field_index(&Design::drivetrain_efficiency)};
  const std::vector<std::size_t> pack_and_weight{
      design_field_index(&Design::battery_resistance_ohm),
      design_field_index(&Design::total_weight_lb)};
  std::mt19937_64 random(11);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  const std::vector<Design> bases = random_designs(200, 12);
  for (const bool physical : {false, true}) {
    const SimulationSettings s{.model = physical ? DriveModel::physical : DriveModel::spec};
    for (std::size_t i = 0; i < bases.size(); ++i) {
      Design base = bases[i];
      if (physical) {
        base.speed_factor = 1.0;
        base.motor_resistance_ohm = uniform(0.01, 0.2);
        base.motor_no_load_current_a = uniform(0.5, 3);
        base.esc_battery_current_limit_a = i % 3 == 0 ? uniform(10, 60) : 0.0;
      }
      const std::vector<std::size_t>& fields =
          i % 2 == 0 ? friction_and_efficiency : pack_and_weight;
      const std::size_t count = 1 + i % kBatchLanes;
      std::vector<ScenarioLanes::LaneValues> values(2);
      for (std::size_t l = 0; l < kBatchLanes; ++l) {
        values[0][l] = i % 2 == 0 ? uniform(0.3, 1.5) : uniform(0.0, 0.05);
        values[1][l] = i % 2 == 0 ? uniform(0.5, 1.0) : uniform(10, 60);
      }
      DesignColumns every_lane;
      every_lane.set_every_lane(base);
      const ScenarioLanes batch{&every_lane, fields, values, count};
      MetricColumns columns;
      compute_scenario_metrics_batch(batch, s, kDistance16Ft, columns, Axle::front, GetParam());
      for (std::size_t l = 0; l < count; ++l) {
        Design plain_design = base;  // written out: the base with the lane's two values
        set_design_field(plain_design, fields[0], values[0][l]);
        set_design_field(plain_design, fields[1], values[1][l]);
        const Metrics plain = compute_metrics(plain_design, s, kDistance16Ft);
        for (const MetricInfo& info : metric_table()) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(columns.at(info.metric, l)),
                    std::bit_cast<std::uint64_t>(plain[info.metric]))
              << (physical ? "physical" : "spec") << " design " << i << ", lane " << l << ", "
              << info.name << ": lanes " << columns.at(info.metric, l) << ", plain "
              << plain[info.metric];
        }
      }
    }
  }
}

// Eight designs in one scenario at a time, as the robust judge's groups run: the scenario's
// friction coefficient and pack resistance in every lane.
TEST_P(LaneKernelBatch, DesignsInOneScenarioEqualThePlainPath) {
  const std::vector<std::size_t> fields{design_field_index(&Design::friction_coefficient),
                                        design_field_index(&Design::battery_resistance_ohm)};
  std::vector<Design> designs = random_designs(400, 13);
  for (std::size_t i = 0; i < designs.size(); ++i) {
    designs[i].speed_factor = 1.0;
    designs[i].motor_resistance_ohm = 0.01 + 0.0005 * static_cast<double>(i % 300);
    designs[i].motor_no_load_current_a = 1.5;
    designs[i].esc_battery_current_limit_a = i % 3 == 0 ? 40.0 : 0.0;
  }
  const double scenarios[][2] = {{0.7, 0.0}, {1.1, 0.015}, {0.9, 0.3}};
  for (const bool physical : {false, true}) {
    const SimulationSettings s{.model = physical ? DriveModel::physical : DriveModel::spec};
    for (std::size_t begin = 0; begin < designs.size(); begin += kBatchLanes) {
      const std::size_t count = std::min(kBatchLanes, designs.size() - begin) - begin / 8 % 3;
      DesignColumns lanes;
      for (std::size_t l = 0; l < kBatchLanes; ++l) {
        lanes.set_lane(l, designs[begin + std::min(l, count - 1)]);
      }
      for (const auto& scenario : scenarios) {
        std::vector<ScenarioLanes::LaneValues> values(2);
        values[0].fill(scenario[0]);
        values[1].fill(scenario[1]);
        MetricColumns columns;
        compute_scenario_metrics_batch({&lanes, fields, values, count}, s, kDistance16Ft, columns,
                                       Axle::front, GetParam());
        for (std::size_t l = 0; l < count; ++l) {
          Design d = designs[begin + l];  // written out: the design with the scenario's values
          d.friction_coefficient = scenario[0];
          d.battery_resistance_ohm = scenario[1];
          const Metrics plain = compute_metrics(d, s, kDistance16Ft);
          for (const MetricInfo& info : metric_table()) {
            ASSERT_EQ(std::bit_cast<std::uint64_t>(columns.at(info.metric, l)),
                      std::bit_cast<std::uint64_t>(plain[info.metric]))
                << (physical ? "physical" : "spec") << " design " << begin + l << ", " << info.name
                << ": lanes " << columns.at(info.metric, l) << ", plain " << plain[info.metric];
          }
        }
      }
    }
  }
}

TEST_P(LaneKernelBatch, TheEulerMethodIsComputedDesignByDesign) {
  expect_batch_equals_plain(random_designs(64, 7), SimulationSettings{Method::euler, 0.02, 5.0},
                            kDistance16Ft);
}

TEST_P(LaneKernelBatch, DegenerateCurvesFallBackToThePlainPath) {
  // Torque so small against the no-load speed that the line's slope underflows to -0: the curve
  // looks flat to ExactMotion, which the lanes leave to compute_metrics.
  Design tiny_torque;
  tiny_torque.current_limit_a = 1e-300;
  tiny_torque.motor_kv_rpm_per_volt = 1e300;
  Design huge_inertia;
  huge_inertia.rotor_inertia_kg_m2 = 1e300;
  expect_batch_equals_plain({tiny_torque, huge_inertia, Design{}}, SimulationSettings{},
                            kDistance16Ft);
}

// --- the physical model ------------------------------------------------------------------------

constexpr SimulationSettings kPhysical{.model = DriveModel::physical};

// physical-sweep.json's assumed motor and pack on the spec's robot.
Design physical_design() {
  Design d;
  d.motor_resistance_ohm = 0.035;
  d.motor_no_load_current_a = 1.8;
  d.battery_resistance_ohm = 0.015;
  return d;
}

// One design of each kind of curve: what limits the torque from rest, and after.
struct PhysicalCase {
  const char* name;
  Design design;
};

std::vector<PhysicalCase> physical_cases() {
  std::vector<PhysicalCase> out;
  out.push_back({"traction-limited, then full duty", physical_design()});
  Design phase = physical_design();
  phase.current_limit_a = 20.0;  // below the 32 A at which the traction limit binds
  out.push_back({"phase-limited, then full duty", phase});
  Design full = physical_design();
  full.motor_resistance_ohm = 1.0;  // stall current 22.2 V / 1.03 ohm: below 20 A and 32 A
  out.push_back({"full duty from rest", full});
  Design battery = physical_design();
  battery.esc_battery_current_limit_a = 20.0;
  out.push_back({"battery-limited arc", battery});
  Design unbound = physical_design();
  unbound.esc_battery_current_limit_a = 200.0;  // given, never the least
  out.push_back({"battery limit never binding", unbound});
  Design never = physical_design();
  never.current_limit_a = 1.0;  // below the no-load current
  out.push_back({"never moving", never});
  Design knee = physical_design();
  knee.battery_resistance_ohm = 0.2;
  knee.motors_per_side = 2.0;  // the pack's maximum-power point at 22.2 / (2 * 4 * 0.2) A
  out.push_back({"pack past its maximum-power point", knee});
  Design rolling = physical_design();
  rolling.rolling_resistance_coefficient = 0.05;
  rolling.rotor_inertia_kg_m2 = 5e-6;
  rolling.cog_from_rear_contact_in = 3.0;
  rolling.cog_to_front_contact_in = 4.0;
  rolling.motor_heat_capacity_j_per_k = 30.0;
  out.push_back({"rolling resistance, inertia, centre of gravity, heat capacity", rolling});
  Design no_sag = physical_design();
  no_sag.battery_resistance_ohm = 0.0;
  out.push_back({"no pack resistance", no_sag});
  return out;
}

// The kinds of a design's curve segments, in order (empty: never moves).
std::vector<SegmentKind> segment_kinds(const Design& d) {
  const PhysicalCurve curve(physical_constants(d, Axle::front));
  std::vector<SegmentKind> out;
  for (std::size_t i = 0; i < curve.size(); ++i) out.push_back(curve[i].kind);
  return out;
}

TEST(MetricsBatch, ThePhysicalCasesHaveTheCurvesTheyAreNamedFor) {
  using K = SegmentKind;
  const std::vector<PhysicalCase> cases = physical_cases();
  EXPECT_EQ(segment_kinds(cases[0].design), (std::vector{K::traction_limited, K::full_duty}));
  EXPECT_EQ(segment_kinds(cases[1].design), (std::vector{K::phase_limited, K::full_duty}));
  EXPECT_EQ(segment_kinds(cases[2].design), (std::vector{K::full_duty}));
  const std::vector<K> arc = segment_kinds(cases[3].design);
  EXPECT_NE(std::find(arc.begin(), arc.end(), K::battery_limited), arc.end());
  EXPECT_EQ(segment_kinds(cases[4].design), (std::vector{K::traction_limited, K::full_duty}));
  EXPECT_TRUE(segment_kinds(cases[5].design).empty());
  // The knee: full duty starts above V_oc / (2 M R_b).
  const Design& knee = cases[6].design;
  const PhysicalCurve curve(physical_constants(knee, Axle::front));
  const double sag = 2.0 * knee.motors_per_side * knee.battery_resistance_ohm;
  EXPECT_GT(curve.available_current(curve[curve.size() - 1].omega_start_rad_s),
            knee.battery_voltage_v / (2.0 * sag));
}

// Physical designs over wide ranges: every segment kind, with and without a battery limit, pack
// resistance, rolling resistance and inertia.
std::vector<Design> random_physical_designs(std::size_t count, std::uint64_t seed) {
  std::vector<Design> out = random_designs(count, seed);
  std::mt19937_64 random(seed + 1000);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  for (std::size_t i = 0; i < out.size(); ++i) {
    Design& d = out[i];
    d.motor_resistance_ohm = uniform(0.005, 0.5);
    d.motor_no_load_current_a = i % 5 == 0 ? 0.0 : uniform(0, 4);
    d.motors_per_side = i % 2 == 0 ? 1.0 : 2.0;
    d.battery_resistance_ohm = i % 7 == 0 ? 0.0 : uniform(0, 0.1);
    // The battery limit's power must stay positive: V_oc - M R_b B > 0.
    const double most =
        d.battery_resistance_ohm > 0.0
            ? d.battery_voltage_v / (2.0 * d.motors_per_side * d.battery_resistance_ohm)
            : 200.0;
    d.esc_battery_current_limit_a = i % 3 == 0 ? uniform(0.5, 0.99) * std::min(most, 200.0) : 0.0;
    d.rolling_resistance_coefficient = i % 4 == 0 ? uniform(0, 0.2) : 0.0;
    d.motor_heat_capacity_j_per_k = i % 2 == 0 ? uniform(5, 100) : 0.0;
  }
  return out;
}

TEST(MetricsBatch, TheRandomPhysicalDesignsCoverEverySegmentKind) {
  bool seen[4] = {};
  std::size_t never = 0;
  for (const Design& d : random_physical_designs(4'000, 11)) {
    const std::vector<SegmentKind> kinds = segment_kinds(d);
    if (kinds.empty()) ++never;
    for (const SegmentKind k : kinds) seen[static_cast<std::size_t>(k)] = true;
  }
  for (const bool s : seen) EXPECT_TRUE(s);
  EXPECT_GT(never, 0u);
}

TEST_P(LaneKernelBatch, PhysicalEqualsThePlainPathOnEveryKindOfCurve) {
  std::vector<Design> designs;
  for (const PhysicalCase& c : physical_cases()) designs.push_back(c.design);
  expect_batch_equals_plain(designs, kPhysical, kDistance16Ft);
  // Mixed within batches of eight, in many orders.
  std::mt19937_64 random(12);
  std::vector<Design> mixed;
  for (int round = 0; round < 40; ++round) {
    std::shuffle(designs.begin(), designs.end(), random);
    mixed.insert(mixed.end(), designs.begin(), designs.end());
  }
  expect_batch_equals_plain(mixed, kPhysical, kDistance16Ft);
  expect_batch_equals_plain(mixed, kPhysical, kDistance16Ft, Axle::rear);
}

TEST_P(LaneKernelBatch, PhysicalEqualsThePlainPathOnRandomDesigns) {
  expect_batch_equals_plain(random_physical_designs(4'000, 11), kPhysical, kDistance16Ft);
  expect_batch_equals_plain(random_physical_designs(1'000, 13), kPhysical, kDistance16Ft,
                            Axle::rear);
}

TEST_P(LaneKernelBatch, PhysicalEqualsThePlainPathInBatchesWithoutABatteryLimit) {
  // As in physical-sweep.json: no design of a batch has a battery-current limit.
  std::vector<Design> designs = random_physical_designs(2'000, 16);
  for (Design& d : designs) d.esc_battery_current_limit_a = 0.0;
  expect_batch_equals_plain(designs, kPhysical, kDistance16Ft);
}

TEST_P(LaneKernelBatch, PhysicalEqualsThePlainPathForDistancesAndRunLengths) {
  const std::vector<Design> designs = random_physical_designs(400, 14);
  for (const double distance : {1e-9, 0.05, 1.0, 4.88, 30.0, 1e6}) {
    SCOPED_TRACE(distance);
    expect_batch_equals_plain(designs, kPhysical, distance);
  }
  expect_batch_equals_plain(designs, kPhysical, std::nullopt);
  for (const double total : {1e-4, 0.05, 0.5, 60.0}) {
    SCOPED_TRACE(total);
    SimulationSettings s = kPhysical;
    s.total_time_s = total;
    expect_batch_equals_plain(designs, s, kDistance16Ft);
  }
}

TEST_P(LaneKernelBatch, PhysicalEqualsThePlainPathForEveryBatchSize) {
  std::vector<Design> designs;
  for (const PhysicalCase& c : physical_cases()) designs.push_back(c.design);
  designs.resize(kBatchLanes);
  for (std::size_t n = 1; n <= kBatchLanes; ++n) {
    SCOPED_TRACE(n);
    expect_batch_equals_plain(
        std::vector<Design>(designs.begin(), designs.begin() + static_cast<std::ptrdiff_t>(n)),
        kPhysical, kDistance16Ft);
  }
}

// Curves with a battery-limited arc, each named by its segments.
std::vector<PhysicalCase> battery_arc_cases() {
  std::vector<PhysicalCase> out;
  Design after_traction = physical_design();
  after_traction.esc_battery_current_limit_a = 20.0;  // sqrt(P / R_m) = 112 A at rest: above 32 A
  out.push_back({"traction-limited, arc, full duty", after_traction});
  Design after_phase = physical_design();
  after_phase.current_limit_a = 20.0;
  after_phase.esc_battery_current_limit_a = 15.0;
  out.push_back({"phase-limited, arc, full duty", after_phase});
  Design from_rest = physical_design();
  from_rest.motor_resistance_ohm = 0.2;  // sqrt(P / R_m) = 23.6 A at rest, below 32 A
  from_rest.motor_no_load_current_a = 0.0;
  from_rest.esc_battery_current_limit_a = 5.0;
  out.push_back({"arc from rest, full duty", from_rest});
  Design to_top = physical_design();
  to_top.esc_battery_current_limit_a = 1.5;  // B below the no-load current: I_1 = I_3 = B never
  out.push_back({"arc from rest to top speed", to_top});
  Design traction_to_top = to_top;
  traction_to_top.motor_resistance_ohm = 0.02;
  out.push_back({"traction-limited, arc to top speed", traction_to_top});
  Design phase_to_top = to_top;
  phase_to_top.current_limit_a = 20.0;
  out.push_back({"phase-limited, arc to top speed", phase_to_top});
  // The other cases' rolling resistance and heat capacity, and their pack without resistance,
  // with two motors and given a battery limit that binds after the traction limit.
  for (const PhysicalCase& c : physical_cases()) {
    const std::string name = c.name;
    if (name.starts_with("rolling resistance") || name == "no pack resistance") {
      Design d = c.design;
      d.motors_per_side = 2.0;
      d.esc_battery_current_limit_a = 12.0;
      out.push_back({c.name, d});
    }
  }
  return out;
}

TEST(MetricsBatch, TheBatteryArcCasesHaveTheCurvesTheyAreNamedFor) {
  using K = SegmentKind;
  const std::vector<PhysicalCase> cases = battery_arc_cases();
  const std::vector<std::vector<K>> want = {
      {K::traction_limited, K::battery_limited, K::full_duty},
      {K::phase_limited, K::battery_limited, K::full_duty},
      {K::battery_limited, K::full_duty},
      {K::battery_limited},
      {K::traction_limited, K::battery_limited},
      {K::phase_limited, K::battery_limited},
      {K::traction_limited, K::battery_limited, K::full_duty},
      {K::traction_limited, K::battery_limited, K::full_duty}};
  ASSERT_EQ(cases.size(), want.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(segment_kinds(cases[i].design), want[i]) << cases[i].name;
  }
}

TEST_P(LaneKernelBatch, PhysicalEqualsThePlainPathWithBatteryArcsInTheBatch) {
  // The arcs shuffled among every other kind of curve, eight to a batch, with distances and run
  // lengths that end before, on and after each arc.
  std::vector<Design> designs;
  for (const PhysicalCase& c : battery_arc_cases()) designs.push_back(c.design);
  for (const PhysicalCase& c : physical_cases()) designs.push_back(c.design);
  std::mt19937_64 random(17);
  std::vector<Design> mixed;
  for (int round = 0; round < 12; ++round) {
    std::shuffle(designs.begin(), designs.end(), random);
    mixed.insert(mixed.end(), designs.begin(), designs.end());
  }
  for (const double distance : {0.05, 1.0, kDistance16Ft, 30.0}) {
    SCOPED_TRACE(distance);
    expect_batch_equals_plain(mixed, kPhysical, distance);
  }
  expect_batch_equals_plain(mixed, kPhysical, kDistance16Ft, Axle::rear);
  expect_batch_equals_plain(mixed, kPhysical, std::nullopt);
  for (const double total : {0.05, 0.7, 60.0}) {
    SCOPED_TRACE(total);
    SimulationSettings s = kPhysical;
    s.total_time_s = total;
    expect_batch_equals_plain(mixed, s, kDistance16Ft);
  }
}

TEST_P(LaneKernelBatch, PhysicalEulerIsComputedDesignByDesign) {
  expect_batch_equals_plain(random_physical_designs(32, 15),
                            SimulationSettings{Method::euler, 0.02, 5.0, DriveModel::physical},
                            kDistance16Ft);
}

}  // namespace
}  // namespace drivesweep
