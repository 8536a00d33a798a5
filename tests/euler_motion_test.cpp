// Tests of run_euler, the spec calculator's explicit Euler loop (spec Section 12, eqs. 74-79).
// Expected values come from tests/data/reference/default-design-euler-dt0.02.csv and
// default-design.json, or from the spec's loop and equations written out here.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/euler_motion.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "support/by_hand.hpp"
#include "support/near.hpp"
#include "support/paths.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;
using test::near_rel;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Relative check, or absolute 1e-12 where the reference is exactly 0.
::testing::AssertionResult matches_reference(double got, double want) {
  if (want == 0.0) {
    if (std::fabs(got) <= 1e-12) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << std::setprecision(17) << "got " << got << ", want 0";
  }
  return near_rel(got, want, 1e-9);
}

struct CsvRow {
  double time_s = 0, speed_m_per_s = 0, accel_g = 0, force_n = 0, torque_nm = 0;
  std::string status;
};

std::vector<CsvRow> load_reference_csv() {
  std::ifstream in(test::reference_path("default-design-euler-dt0.02.csv"));
  EXPECT_TRUE(in.good()) << "cannot open the reference Euler CSV";
  std::vector<CsvRow> rows;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,speed_m_per_s,accel_g,force_n,torque_nm,status");
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    EXPECT_EQ(cells.size(), 6u) << line;
    if (cells.size() != 6u) continue;
    rows.push_back({std::stod(cells[0]), std::stod(cells[1]), std::stod(cells[2]),
                    std::stod(cells[3]), std::stod(cells[4]), cells[5]});
  }
  return rows;
}

MotionConstants default_constants() {
  const Design d;
  return motion_constants(d, derive_constants(d), Axle::front);
}

SimulationSettings euler_settings(double dt, double t_end) {
  SimulationSettings s;
  s.method = Method::euler;
  s.time_step_s = dt;
  s.total_time_s = t_end;
  return s;
}

std::vector<EulerRow> collect_rows(const MotionConstants& c, const SimulationSettings& s,
                                   double distance_m, EulerSummary* summary = nullptr) {
  std::vector<EulerRow> rows;
  const EulerSummary out =
      run_euler(c, s, distance_m, [&rows](const EulerRow& r) { rows.push_back(r); });
  if (summary != nullptr) *summary = out;
  return rows;
}

double reference_exact_time_16_ft() {
  return test::reference_json("default-design.json")
      .at("time_to_distance_s")
      .at("16_ft")
      .get<double>();
}

TEST(EulerMotion, DefaultDesignReproducesReferenceCsvRowByRow) {
  const std::vector<CsvRow> ref = load_reference_csv();
  ASSERT_EQ(ref.size(), 251u);  // t = 0, 0.02, ..., 5
  EulerSummary summary;
  const std::vector<EulerRow> rows =
      collect_rows(default_constants(), euler_settings(0.02, 5.0), 16 * kFt, &summary);
  ASSERT_EQ(rows.size(), ref.size());
  EXPECT_EQ(summary.rows, ref.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const EulerRow& r = rows[i];
    const CsvRow& w = ref[i];
    EXPECT_TRUE(matches_reference(r.time_s, w.time_s)) << "row " << i << " time";
    EXPECT_TRUE(matches_reference(r.speed_m_per_s, w.speed_m_per_s)) << "row " << i << " speed";
    EXPECT_TRUE(matches_reference(r.accel_m_per_s2 / kG, w.accel_g)) << "row " << i << " accel";
    EXPECT_TRUE(matches_reference(r.force_n, w.force_n)) << "row " << i << " force";
    EXPECT_TRUE(matches_reference(r.torque_nm, w.torque_nm)) << "row " << i << " torque";
    ASSERT_TRUE(w.status == "LIMIT" || w.status == "MOTOR") << w.status;
    EXPECT_EQ(r.traction_limited, w.status == "LIMIT") << "row " << i << " status";
  }
  EXPECT_TRUE(matches_reference(summary.speed_at_end_m_per_s, ref.back().speed_m_per_s));
}

TEST(EulerMotion, DistanceIsTheTrapezoidOfTheReferenceSpeeds) {
  // x_{n+1} = x_n + (v_n + v_{n+1}) dt / 2 (the exact integral of the speed under constant a_n),
  // from the reference speeds; they carry 10 significant digits, so 1e-9 holds.
  const std::vector<CsvRow> ref = load_reference_csv();
  EulerSummary summary;
  const std::vector<EulerRow> rows =
      collect_rows(default_constants(), euler_settings(0.02, 5.0), 16 * kFt, &summary);
  ASSERT_EQ(rows.size(), ref.size());
  double x = 0.0;
  EXPECT_EQ(rows[0].distance_m, 0.0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    x += 0.5 * (ref[i - 1].speed_m_per_s + ref[i].speed_m_per_s) * 0.02;
    EXPECT_TRUE(near_rel(rows[i].distance_m, x, 1e-9)) << "row " << i;
  }
  EXPECT_TRUE(near_rel(summary.distance_at_end_m, x, 1e-9));
}

TEST(EulerMotion, TimeToDistanceIsInterpolatedOnTheStepParabola) {
  // From the reference rows: find the step where the trapezoid distance passes 16 ft, then
  // solve x_n + v_n tau + a_n tau^2 / 2 = target for tau by bisection.
  const std::vector<CsvRow> ref = load_reference_csv();
  const double target = 16 * kFt;
  double x = 0.0, t_ref = kInf;
  for (std::size_t i = 0; i + 1 < ref.size(); ++i) {
    const double next = x + 0.5 * (ref[i].speed_m_per_s + ref[i + 1].speed_m_per_s) * 0.02;
    if (next >= target) {
      const double v = ref[i].speed_m_per_s, a = ref[i].accel_g * kG;
      double lo = 0.0, hi = 0.02;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (x + v * mid + 0.5 * a * mid * mid < target ? lo : hi) = mid;
      }
      t_ref = ref[i].time_s + 0.5 * (lo + hi);
      break;
    }
    x = next;
  }
  ASSERT_TRUE(std::isfinite(t_ref));
  const EulerSummary s = run_euler(default_constants(), euler_settings(0.02, 5.0), target);
  EXPECT_TRUE(near_rel(s.time_to_distance_s, t_ref, 1e-9));
}

TEST(EulerMotion, TimeToDistanceConvergesToExactAtFirstOrder) {
  // Explicit Euler is first order: the error is C dt + O(dt^2), so each tenfold cut of dt cuts
  // the error tenfold. The clamp's kink at the knee only adds an O(dt^2) term (the torque is
  // continuous there), and the interpolation inside the last step is exact for that step. A
  // ratio in [5, 20] allows the O(dt^2) remainder at dt = 0.02 while still rejecting zeroth
  // order (ratio ~1) and second order (ratio ~100).
  const double exact = reference_exact_time_16_ft();
  const MotionConstants c = default_constants();
  double errors[3];
  const double steps[3] = {0.02, 0.002, 0.0002};
  for (int i = 0; i < 3; ++i) {
    const EulerSummary s = run_euler(c, euler_settings(steps[i], 5.0), 16 * kFt);
    ASSERT_TRUE(std::isfinite(s.time_to_distance_s)) << "dt = " << steps[i];
    errors[i] = std::fabs(s.time_to_distance_s - exact);
  }
  for (int i = 0; i < 2; ++i) {
    const double ratio = errors[i] / errors[i + 1];
    EXPECT_GE(ratio, 5.0) << "dt " << steps[i] << " error " << errors[i] << ", dt " << steps[i + 1]
                          << " error " << errors[i + 1];
    EXPECT_LE(ratio, 20.0) << "dt " << steps[i] << " error " << errors[i] << ", dt " << steps[i + 1]
                           << " error " << errors[i + 1];
  }
  EXPECT_LT(errors[2], 1e-3);
}

TEST(EulerMotion, RowCountFollowsTheSpecLoopWithAccumulatedTime) {
  // while (time <= t_end) { ...; time += dt; } as in the spec's main.cpp.
  const MotionConstants c = default_constants();
  for (const auto& [dt, t_end] : {std::pair{0.02, 5.0}, std::pair{0.1, 0.3}, std::pair{0.3, 1.0},
                                  std::pair{0.002, 5.0}, std::pair{0.07, 1.0}}) {
    std::size_t expected = 0;
    std::vector<double> times;
    for (double t = 0.0; t <= t_end; t += dt) {
      ++expected;
      times.push_back(t);
    }
    const std::vector<EulerRow> rows = collect_rows(c, euler_settings(dt, t_end), 1.0);
    ASSERT_EQ(rows.size(), expected) << "dt " << dt << " t_end " << t_end;
    for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].time_s, times[i]);
  }
}

TEST(EulerMotion, EachRowFollowsTheSpecUpdateBeforeTheStep) {
  // Rows hold the state before the update: v_{n+1} = v_n + a_n dt exactly in the limit phase,
  // and the force is tau_m / K (eq. 70).
  const MotionConstants c = default_constants();
  const std::vector<EulerRow> rows = collect_rows(c, euler_settings(0.02, 1.0), 1.0);
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[0].speed_m_per_s, 0.0);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    EXPECT_TRUE(near_rel(rows[i + 1].speed_m_per_s - rows[i].speed_m_per_s,
                         rows[i].accel_m_per_s2 * 0.02, 1e-9))
        << "row " << i;
    EXPECT_TRUE(near_rel(rows[i].force_n, rows[i].torque_nm / c.k_sys_m_per_rad, 1e-14));
  }
}

TEST(EulerMotion, DistanceNotReachedByTEndIsInfinite) {
  const MotionConstants c = default_constants();
  // Top speed is ~6.9 m/s, so 100 m takes far more than 5 s.
  const EulerSummary s = run_euler(c, euler_settings(0.02, 5.0), 100.0);
  EXPECT_EQ(s.time_to_distance_s, kInf);
  // 16 ft is reached at ~1.1 s: not within t_end = 1 s.
  const EulerSummary short_run = run_euler(c, euler_settings(0.02, 1.0), 16 * kFt);
  EXPECT_EQ(short_run.time_to_distance_s, kInf);
}

TEST(EulerMotion, ZeroCurrentLimitNeverMoves) {
  Design d;
  d.current_limit_a = 0.0;
  const MotionConstants c = motion_constants(d, derive_constants(d), Axle::front);
  EulerSummary summary;
  const std::vector<EulerRow> rows = collect_rows(c, euler_settings(0.02, 5.0), 16 * kFt, &summary);
  EXPECT_EQ(rows.size(), 251u);
  for (const EulerRow& r : rows) {
    EXPECT_EQ(r.speed_m_per_s, 0.0);
    EXPECT_EQ(r.accel_m_per_s2, 0.0);
    EXPECT_EQ(r.torque_nm, 0.0);
    EXPECT_EQ(r.force_n, 0.0);
    EXPECT_EQ(r.distance_m, 0.0);
    EXPECT_FALSE(r.traction_limited);
  }
  EXPECT_EQ(summary.time_to_distance_s, kInf);
  EXPECT_EQ(summary.speed_at_end_m_per_s, 0.0);
  EXPECT_EQ(summary.distance_at_end_m, 0.0);
}

}  // namespace
}  // namespace drivesweep
