// The batch evaluator's kernel, included by one translation unit per instruction set
// (metrics_lanes_*.cpp), each of which names the functions DRIVESWEEP_LANE_KERNEL (designs in
// lanes) and DRIVESWEEP_SCENARIO_LANE_KERNEL (one design's scenarios in lanes). The whole unit
// is compiled for its instruction set, so the lanes (detail/native_lanes.hpp) are its native
// registers and every operation on them one of its instructions (GCC's
// -Wvector-operation-performance is an error here). Every helper has internal linkage or is
// always inlined: no out-of-line copy built for one instruction set can be shared with another
// unit (a ctest checks the objects for that).
//
// Each stage is the scalar path's formulas on eight lanes at once, its operations in its order:
// IEEE arithmetic rounds a lane as it rounds a double.

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "drivesweep/model/detail/exponential_time_solve.hpp"
#include "drivesweep/model/detail/native_lanes.hpp"
#include "drivesweep/model/detail/portable_exp.hpp"
#include "drivesweep/model/exact_motion.hpp"
#include "drivesweep/model/metrics_batch.hpp"
#include "drivesweep/model/units.hpp"
#include "model/metrics_lanes.hpp"

#if !defined(DRIVESWEEP_LANE_KERNEL) || !defined(DRIVESWEEP_SCENARIO_LANE_KERNEL)
#error \
    "define DRIVESWEEP_LANE_KERNEL and DRIVESWEEP_SCENARIO_LANE_KERNEL before including this file"
#endif

namespace drivesweep::lanes {

static_assert(kBatchLanes == kLaneCount, "a batch fills the kernel's vector lanes");

namespace {

using V = LaneDoubles;
using M = LaneMask;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLargest = std::numeric_limits<double>::max();

[[gnu::always_inline]] inline V broadcast(double x) { return V::broadcast(x); }

// The lanes below `count` whose mask is clear, bit l for lane l.
[[gnu::always_inline]] inline unsigned uncovered_lanes(M covered, std::size_t count) noexcept {
  return ~set_lanes(covered) & ((1u << count) - 1u);
}

// One design per lane; lanes past the batch's size repeat its last design.
struct LaneDesigns {
  V weight_lb, mu, kv, volts, amps, speed_factor, efficiency, gear;
  V front_diameter_in, front_pulley, front_motor_pulley;
  V rear_diameter_in, rear_pulley, rear_motor_pulley;
  V front_pulley_inertia, rear_pulley_inertia, rotor_inertia;
  V cog_p, cog_q;
};

struct LaneResults {
  V metric[kSpecMetricCount];  // indexed by Metric: the spec model's metrics
  M covered;                   // clear: the lane's design is left to compute_metrics
};

// derive_constants and motion_constants (eqs. 60-69, 44) for the chosen axle.
struct LaneConstants {
  V k_front, k_rear, k, kt, omega_nl, tau0, tau_limit, inertia, weight;
};

// The motion of the clamped motor curve: an optional flat phase at tau_limit up to the knee,
// then the exponential approach to omega_NL that never ends (ExactMotion's phases for it).
struct LaneMotion {
  V alpha, flat_time, flat_angle, exp_omega_start, omega_target, time_constant;
  M has_torque, has_flat;
};

[[gnu::always_inline]] inline V& at(LaneResults& r, Metric m) {
  return r.metric[static_cast<std::size_t>(m)];
}

[[gnu::always_inline]] inline LaneConstants constants(const LaneDesigns& d,
                                                      bool rear_axle) noexcept {
  using namespace units;
  LaneConstants c;
  const V mass = d.weight_lb / 2.0 * kKgPerLb;                        // (60)
  c.weight = mass * kStandardGravity;                                 // (61)
  const V front_radius = d.front_diameter_in / 2.0 * kMetresPerInch;  // (62)
  const V rear_radius = d.rear_diameter_in / 2.0 * kMetresPerInch;    // (62)
  const V front_ratio = d.front_pulley / d.front_motor_pulley;        // (63)
  const V rear_ratio = d.rear_pulley / d.rear_motor_pulley;           // (63)
  c.k_front = front_radius / (d.gear * front_ratio);                  // (64)
  c.k_rear = rear_radius / (d.gear * rear_ratio);
  c.kt = 60.0 / (2.0 * kPi * d.kv);                                    // (65)
  c.omega_nl = d.kv * d.volts * d.speed_factor * kRadPerSecondPerRpm;  // (66)
  c.tau0 = d.amps * c.kt * d.efficiency;                               // (67)
  const V front_reduction = d.gear * front_ratio;
  const V rear_reduction = d.gear * rear_ratio;
  const V extra = d.front_pulley_inertia / (front_reduction * front_reduction) +
                  d.rear_pulley_inertia / (rear_reduction * rear_reduction) + d.rotor_inertia;
  c.k = rear_axle ? c.k_rear : c.k_front;
  c.tau_limit = d.mu * c.weight * c.k;   // (68)
  c.inertia = mass * c.k * c.k + extra;  // (44)
  return c;
}

// The metrics of compute_metrics that need no motion.
[[gnu::always_inline]] inline void static_metrics(const LaneDesigns& d, const LaneConstants& c,
                                                  LaneResults& r) noexcept {
  const V applied = select(c.tau_limit < c.tau0, c.tau_limit, c.tau0);  // std::min
  const V difference = select(c.k_front > c.k_rear, c.k_front - c.k_rear, c.k_rear - c.k_front);
  at(r, Metric::k_sys_front_m_per_rad) = c.k_front;
  at(r, Metric::k_sys_rear_m_per_rad) = c.k_rear;
  at(r, Metric::wheel_speed_mismatch_percent) = 100.0 * difference / c.k_front;
  at(r, Metric::top_speed_mph) = c.k * c.omega_nl / units::kMetresPerSecondPerMph;  // (72)
  at(r, Metric::stall_torque_nm) = c.tau0;
  at(r, Metric::traction_limit_torque_nm) = c.tau_limit;
  at(r, Metric::traction_ratio) = c.tau0 / c.tau_limit;
  at(r, Metric::traction_limited_at_stall) = select(c.tau0 >= c.tau_limit, broadcast(1.0), V{});
  at(r, Metric::pushing_force_robot_n) = 2.0 * applied / c.k;                        // (70)
  at(r, Metric::max_accel_g) = applied * c.k / c.inertia / units::kStandardGravity;  // (49)
  at(r, Metric::traction_current_limit_a) = c.tau_limit / (c.kt * d.efficiency);
}

// clamped_motor_curve and ExactMotion's constructor on it. A lane is covered when its phases are
// the usual ones: none (no torque), or an optional flat phase and a never-ending exponential one.
[[gnu::always_inline]] inline LaneMotion motion(const LaneConstants& c, LaneResults& r) noexcept {
  LaneMotion m;
  m.has_torque = (c.tau0 > 0.0) & (c.tau_limit > 0.0) & (c.omega_nl > 0.0);
  const V slope = -c.tau0 / c.omega_nl;  // eq. (35)
  const V knee = c.omega_nl * (1.0 - c.tau_limit / c.tau0);
  m.has_flat = m.has_torque & (c.tau0 > c.tau_limit) & (knee > 0.0);
  m.alpha = c.tau_limit / c.inertia;  // eq. (57)
  m.flat_time = select(m.has_flat, knee / m.alpha, V{});
  m.flat_angle =
      select(m.has_flat, 0.0 + 0.0 * m.flat_time + 0.5 * m.alpha * m.flat_time * m.flat_time, V{});
  m.exp_omega_start = select(m.has_flat, knee, V{});
  m.omega_target = -c.tau0 / slope;
  m.time_constant = -c.inertia / slope;
  const M usual = (slope != 0.0) & (m.flat_time <= kLargest) & (m.time_constant <= kLargest) &
                  (m.exp_omega_start < c.omega_nl) & (c.tau0 + slope * m.exp_omega_start > 0.0) &
                  ~(m.omega_target - c.omega_nl > kAsymptoteRoundOff * m.omega_target);
  r.covered = ~m.has_torque | usual;
  at(r, Metric::traction_limited_time_s) = m.flat_time;  // ExactMotion::flat_first_segment_time
  return m;
}

// The exponential phase's u = tau / T at which it has turned the remaining angle, in the lanes
// that ask for it: each takes the steps ExactMotion would, until its own iteration stops
// (exponential_time_solve.hpp).
[[gnu::always_inline]] inline V solve_exponential_time(M asks, V beta, V a) noexcept {
  const time_solve::Start<V> start = time_solve::start(beta, a);
  V u = start.u;
  M active = asks & ~start.is_the_root;
  for (int i = 0; i < time_solve::kMaxNewtonSteps && any_of(active); ++i) {
    const time_solve::Step<V> step = time_solve::newton_step(u, beta, a);
    const M moves = active & step.moved;
    u = select(moves, step.u, u);
    active = moves & ~step.converged;
  }
  return u;
}

// ExactMotion::time_to_distance, then compute_metrics' cut at total_time_s.
[[gnu::always_inline]] inline V time_to_distance(const LaneConstants& c, const LaneMotion& m,
                                                 const LaneSettings& s) noexcept {
  if (s.distance_m != s.distance_m) return broadcast(kNaN);  // no distance asked for
  if (!(s.distance_m > 0.0)) return V{};
  const V angle = s.distance_m / c.k;
  const M flat = m.has_flat & (angle <= m.flat_angle);
  // The flat phase, w0 = 0: tau = 2 remaining / (0 + sqrt(0 + 2 alpha remaining)).
  const V flat_remaining = angle - 0.0;
  const V root = sqrt(0.0 * 0.0 + 2.0 * m.alpha * flat_remaining);
  const V in_flat = 0.0 + 2.0 * flat_remaining / (0.0 + root);
  // The exponential phase.
  const V remaining = angle - m.flat_angle;
  const V beta = (m.omega_target - m.exp_omega_start) / m.omega_target;
  const V a = remaining / (m.time_constant * m.omega_target);
  const V u = solve_exponential_time(m.has_torque & ~flat, beta, a);
  const V in_exponential = m.flat_time + m.time_constant * u;
  const V t = select(m.has_torque, select(flat, in_flat, in_exponential), broadcast(kInf));
  return select(t > s.total_time_s, broadcast(kInf), t);
}

// ExactMotion::speed_at(total_time_s), in mph.
[[gnu::always_inline]] inline V speed_at_end_mph(const LaneConstants& c, const LaneMotion& m,
                                                 const LaneSettings& s) noexcept {
  const double t = s.total_time_s;
  const M flat = m.has_flat & ~(t >= m.flat_time);
  const V tau = t - m.flat_time;
  const V in_exponential =
      m.omega_target - (m.omega_target - m.exp_omega_start) * portable_exp(-tau / m.time_constant);
  const V in_flat = 0.0 + m.alpha * (t - 0.0);
  const V omega = select(m.has_torque, select(flat, in_flat, in_exponential), V{});
  return c.k * omega / units::kMetresPerSecondPerMph;
}

// normal_loads, eqs. (31), (33); NaN without a centre of gravity.
[[gnu::always_inline]] inline void normal_loads(const LaneDesigns& d, const LaneConstants& c,
                                                LaneResults& r) noexcept {
  const M has_cog = (d.cog_p >= 0.0) & (d.cog_q >= 0.0);
  const V front_share = d.cog_p / (d.cog_p + d.cog_q);
  at(r, Metric::front_normal_load_n) = select(has_cog, c.weight * front_share, broadcast(kNaN));
  at(r, Metric::rear_normal_load_n) =
      select(has_cog, c.weight * (1.0 - front_share), broadcast(kNaN));
}

// A batch's designs field by field: Design's doubles (design_field_index), one vector each.
struct LaneFields {
  V at[kDesignFieldCount];
};

// The spec model's fields are Design's first 19 doubles in a row (the physical model's follow):
// eight designs' fields 0-7, 8-15 and 11-18 are three 8x8 blocks, each loaded row by row and
// transposed into one vector per field.
constexpr std::size_t kDesignFields = 19;
static_assert(offsetof(Design, cog_to_front_contact_in) == (kDesignFields - 1) * sizeof(double));
static_assert(offsetof(Design, motor_resistance_ohm) == kDesignFields * sizeof(double));
constexpr std::size_t kBlockStart[3] = {0, 8, kDesignFields - kLaneCount};

// Fields first to first + 7 of the designs (lanes past `count` repeat its last design).
[[gnu::always_inline]] inline void gather_block(const Design* const* designs, std::size_t count,
                                                std::size_t first, LaneFields& f) noexcept {
  V block[kLaneCount];
  for (std::size_t l = 0; l < kLaneCount; ++l) {
    const Design& design = *designs[l < count ? l : count - 1];
    std::memcpy(&block[l], reinterpret_cast<const char*>(&design) + first * sizeof(double),
                sizeof(V));
  }
  transpose(block);
  for (std::size_t i = 0; i < kLaneCount; ++i) f.at[first + i] = block[i];
}

// The spec model's fields of the designs.
[[gnu::always_inline]] inline void gather(const Design* const* designs, std::size_t count,
                                          LaneFields& f) noexcept {
  for (const std::size_t first : kBlockStart) gather_block(designs, count, first, f);
}

// The fields 0 to `end` - 1 of designs in scenarios: the designs' own, but for the scenarios'
// fields, their values.
[[gnu::always_inline]] inline void gather_scenarios(const ScenarioLanes& batch, std::size_t end,
                                                    LaneFields& f) noexcept {
  for (std::size_t i = 0; i < end; ++i) {
    std::memcpy(&f.at[i], batch.designs->values[i].data(), sizeof(V));
  }
  for (std::size_t j = 0; j < batch.fields.size(); ++j) {
    std::memcpy(&f.at[batch.fields[j]], batch.values[j].data(), sizeof(V));
  }
}

[[gnu::always_inline]] inline LaneDesigns spec_designs(const LaneFields& f) noexcept {
  const auto field = [&](std::size_t offset) { return f.at[offset / sizeof(double)]; };
  LaneDesigns d;
  d.weight_lb = field(offsetof(Design, total_weight_lb));
  d.mu = field(offsetof(Design, friction_coefficient));
  d.kv = field(offsetof(Design, motor_kv_rpm_per_volt));
  d.volts = field(offsetof(Design, battery_voltage_v));
  d.amps = field(offsetof(Design, current_limit_a));
  d.speed_factor = field(offsetof(Design, speed_factor));
  d.efficiency = field(offsetof(Design, drivetrain_efficiency));
  d.gear = field(offsetof(Design, gearbox_reduction));
  d.front_diameter_in = field(offsetof(Design, front_wheel_diameter_in));
  d.front_pulley = field(offsetof(Design, front_pulley_teeth));
  d.front_motor_pulley = field(offsetof(Design, front_motor_pulley_teeth));
  d.rear_diameter_in = field(offsetof(Design, rear_wheel_diameter_in));
  d.rear_pulley = field(offsetof(Design, rear_pulley_teeth));
  d.rear_motor_pulley = field(offsetof(Design, rear_motor_pulley_teeth));
  d.front_pulley_inertia = field(offsetof(Design, front_pulley_inertia_kg_m2));
  d.rear_pulley_inertia = field(offsetof(Design, rear_pulley_inertia_kg_m2));
  d.rotor_inertia = field(offsetof(Design, rotor_inertia_kg_m2));
  d.cog_p = field(offsetof(Design, cog_from_rear_contact_in));
  d.cog_q = field(offsetof(Design, cog_to_front_contact_in));
  return d;
}

// The metrics absent from the spec model (the physical model's, the belts constraint's, which
// the evaluator sets, and the match model's): stored in one block copy per design.
constexpr auto kAbsentInSpecModel = [] {
  std::array<double, kMetricCount - kSpecMetricCount> absent{};
  for (double& x : absent) x = kNaN;
  return absent;
}();

// The results, one vector per metric, transposed back into one Metrics per design (the spec
// model's 16 doubles: two 8x8 blocks; the physical model's metrics NaN); returns the lanes not
// covered, bit l for lane l.
[[gnu::always_inline]] inline unsigned scatter(LaneResults& r, std::size_t count,
                                               Metrics* out) noexcept {
  static_assert(kSpecMetricCount == 2 * kLaneCount);
  V block[2][kLaneCount];
  for (std::size_t b = 0; b < 2; ++b) {
    for (std::size_t m = 0; m < kLaneCount; ++m) block[b][m] = r.metric[b * kLaneCount + m];
    transpose(block[b]);
  }
  for (std::size_t l = 0; l < count; ++l) {
    std::memcpy(&out[l].values[0], &block[0][l], sizeof(V));
    std::memcpy(&out[l].values[kLaneCount], &block[1][l], sizeof(V));
    std::memcpy(&out[l].values[kSpecMetricCount], kAbsentInSpecModel.data(),
                sizeof kAbsentInSpecModel);
  }
  return uncovered_lanes(r.covered, count);
}

// The lanes' metrics as columns: the first `stored` metrics from the lanes, the rest NaN;
// returns the lanes below `count` not covered, bit l for lane l.
[[gnu::always_inline]] inline unsigned store_columns(const V* metric, std::size_t stored, M covered,
                                                     std::size_t count,
                                                     MetricColumns& columns) noexcept {
  for (std::size_t m = 0; m < stored; ++m) {
    std::memcpy(columns.values[m].data(), &metric[m], sizeof(V));
  }
  const V absent = broadcast(kNaN);
  for (std::size_t m = stored; m < kMetricCount; ++m) {
    std::memcpy(columns.values[m].data(), &absent, sizeof(V));
  }
  return uncovered_lanes(covered, count);
}

// compute_metrics' spec model on the lanes.
[[gnu::always_inline]] inline LaneResults evaluate(const LaneDesigns& d,
                                                   const LaneSettings& s) noexcept {
  LaneResults r;
  const LaneConstants c = constants(d, s.rear_axle);
  static_metrics(d, c, r);
  const LaneMotion m = motion(c, r);
  at(r, Metric::time_to_distance_s) = time_to_distance(c, m, s);
  at(r, Metric::speed_at_end_mph) = speed_at_end_mph(c, m, s);
  normal_loads(d, c, r);
  return r;
}

}  // namespace

unsigned DRIVESWEEP_LANE_KERNEL(const Design* const* designs, std::size_t count,
                                const LaneSettings& s, Metrics* out) noexcept {
  LaneFields f;
  gather(designs, count, f);
  LaneResults r = evaluate(spec_designs(f), s);
  return scatter(r, count, out);
}

unsigned DRIVESWEEP_SCENARIO_LANE_KERNEL(const ScenarioLanes& batch, const LaneSettings& s,
                                         MetricColumns& columns) noexcept {
  LaneFields f;
  gather_scenarios(batch, kDesignFields, f);
  const LaneResults r = evaluate(spec_designs(f), s);
  return store_columns(r.metric, kSpecMetricCount, r.covered, batch.count, columns);
}

}  // namespace drivesweep::lanes
