// Tests of compute_metrics_batch against the plain path it must reproduce bit for bit:
// compute_metrics called design by design (ExactMotion on the general piecewise curve). Each
// build of the lanes' kernel is a test parameter; one the CPU cannot run is reported skipped.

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
      for (std::size_t i = 0; i < n; ++i) {
        const Metrics plain = compute_metrics(designs[begin + i], s, distance, axle);
        for (const MetricInfo& info : metric_table()) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(batch[i][info.metric]),
                    std::bit_cast<std::uint64_t>(plain[info.metric]))
              << "design " << begin + i << ", " << info.name << ": batch " << batch[i][info.metric]
              << ", plain " << plain[info.metric];
        }
      }
    }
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

}  // namespace
}  // namespace drivesweep
