// The batch evaluator's kernel for the physical model, included after metrics_lanes_kernel.inc
// by the same translation units (one per instruction set), which name the functions
// DRIVESWEEP_PHYSICAL_LANE_KERNEL and DRIVESWEEP_PHYSICAL_SCENARIO_LANE_KERNEL. It covers the
// common curve: no battery-limited segment, and an optional flat segment (traction- or
// phase-limited) from rest followed by the full-duty one to top speed; it leaves every other design
// (a battery arc, a design that never moves) to compute_metrics.
//
// Each stage is the plain path's formulas (physical_curve.cpp, physical_motion.cpp,
// sprint_integrals.cpp, physical_metrics.cpp) on eight lanes at once, its operations in its
// order; std::min and std::max on the same comparisons; portable_expm1 in both.

#if !defined(DRIVESWEEP_PHYSICAL_LANE_KERNEL) || !defined(DRIVESWEEP_PHYSICAL_SCENARIO_LANE_KERNEL)
#error "define DRIVESWEEP_PHYSICAL_LANE_KERNEL and DRIVESWEEP_PHYSICAL_SCENARIO_LANE_KERNEL first"
#endif

#include "drivesweep/model/detail/physical_curve_formulas.hpp"
#include "drivesweep/model/detail/sprint_formulas.hpp"

namespace drivesweep::lanes {
namespace {

// std::min(a, b) and std::max(a, b), lane by lane.
using physical_formulas::max_of;
using physical_formulas::min_of;

// The kinds of a segment (SegmentKind's order), as lane values.
constexpr double kTraction = 0.0;
constexpr double kPhase = 1.0;
constexpr double kFullDuty = 2.0;

// The physical model's fields (Design's doubles 19-25), one vector each.
struct LanePhysicalDesigns {
  V motor_resistance, no_load_current, motors_per_side, battery_resistance, battery_limit;
  V rolling_coefficient, heat_capacity;
};

// Design's doubles 18-25: one more 8x8 block (the match model's fields follow; the kernel reads
// none of them).
constexpr std::size_t kPhysicalBlockStart = kDesignFields - 1;
static_assert(offsetof(Design, motor_heat_capacity_j_per_k) ==
              (kPhysicalBlockStart + kLaneCount - 1) * sizeof(double));

[[gnu::always_inline]] inline LanePhysicalDesigns physical_designs(const LaneFields& f) noexcept {
  const auto field = [&](std::size_t offset) { return f.at[offset / sizeof(double)]; };
  LanePhysicalDesigns p;
  p.motor_resistance = field(offsetof(Design, motor_resistance_ohm));
  p.no_load_current = field(offsetof(Design, motor_no_load_current_a));
  p.motors_per_side = field(offsetof(Design, motors_per_side));
  p.battery_resistance = field(offsetof(Design, battery_resistance_ohm));
  p.battery_limit = field(offsetof(Design, esc_battery_current_limit_a));
  p.rolling_coefficient = field(offsetof(Design, rolling_resistance_coefficient));
  p.heat_capacity = field(offsetof(Design, motor_heat_capacity_j_per_k));
  return p;
}

// physical_constants and the PhysicalCurve's derived currents.
struct LanePhysicalConstants {
  V k, kt, torque_per_amp, motors_on_pack, volts, motor_resistance, battery_resistance;
  V phase_limit, battery_limit, battery_power, no_load_current, tau_limit, rolling_torque;
  V inertia, series_resistance, sag_resistance, balance, traction_current;
  M has_battery_limit;
  bool any_battery_limit;
};

[[gnu::always_inline]] inline LanePhysicalConstants lane_physical_constants(
    const LaneDesigns& d, const LanePhysicalDesigns& p, const LaneConstants& c) noexcept {
  LanePhysicalConstants q;
  const V n = p.motors_per_side;
  q.k = c.k;
  q.kt = c.kt;
  q.torque_per_amp = n * d.efficiency * c.kt;
  q.motors_on_pack = 2.0 * n;
  q.volts = d.volts;
  q.motor_resistance = p.motor_resistance;
  q.battery_resistance = p.battery_resistance;
  q.phase_limit = d.amps;
  q.has_battery_limit = p.battery_limit > 0.0;
  q.any_battery_limit = any_of(q.has_battery_limit);
  q.battery_limit = p.battery_limit;
  q.battery_power =
      (d.volts - q.motors_on_pack * p.battery_resistance * p.battery_limit) * p.battery_limit;
  q.no_load_current = p.no_load_current;
  q.tau_limit = c.tau_limit;
  q.rolling_torque = p.rolling_coefficient * c.weight * c.k;
  q.inertia = c.inertia + (n - 1.0) * d.rotor_inertia;
  q.series_resistance = q.motor_resistance + q.motors_on_pack * q.battery_resistance;
  q.sag_resistance = q.motors_on_pack * q.battery_resistance;
  q.balance = q.no_load_current + q.rolling_torque / q.torque_per_amp;
  q.traction_current = q.no_load_current + q.tau_limit / q.torque_per_amp;
  return q;
}

// I_3 at back-EMF e; +infinity without a battery limit (in every lane when no design of the
// batch has one, as in physical-sweep.json, without the square roots).
[[gnu::always_inline]] inline V battery_limited_current(const LanePhysicalConstants& q,
                                                        V emf) noexcept {
  if (!q.any_battery_limit) return broadcast(kInf);
  const V p = q.battery_power;
  const V root = sqrt(physical_formulas::battery_root_argument(emf, q.motor_resistance, p));
  return select(q.has_battery_limit, physical_formulas::battery_limited_current(p, emf, root),
                broadcast(kInf));
}

// The drive torque at back-EMF e (PhysicalCurve::drive_torque).
[[gnu::always_inline]] inline V drive_torque(const LanePhysicalConstants& q, V emf) noexcept {
  const V i1 = physical_formulas::full_duty_current(q.volts, emf, q.series_resistance);
  const V i3 = battery_limited_current(q, emf);
  const V available = physical_formulas::available_current(i1, q.phase_limit, i3);
  return physical_formulas::drive_torque(q.torque_per_amp, available, q.no_load_current);
}

// The kind of segment at back-EMF e (PhysicalCurve::kind_at).
[[gnu::always_inline]] inline V segment_kind(const LanePhysicalConstants& q, V emf) noexcept {
  return physical_formulas::segment_kind(q.volts, emf, q.series_resistance, q.motor_resistance,
                                         q.battery_power, q.phase_limit, q.traction_current,
                                         q.tau_limit, q.has_battery_limit);
}

// PhysicalCurve::speed_where_current_falls_to.
[[gnu::always_inline]] inline V speed_where_current_falls_to(const LanePhysicalConstants& q,
                                                             V current) noexcept {
  return physical_formulas::speed_where_current_falls_to(current, q.volts, q.series_resistance,
                                                         q.motor_resistance, q.battery_power, q.kt,
                                                         q.phase_limit, q.has_battery_limit);
}

// The curve's segments when they are the common ones: an optional flat segment from rest to
// flat_end, then full duty to top speed.
struct LaneCurve {
  V top_speed, stall, flat_end, flat_kind;
  M moves, has_flat, common;
};

// PhysicalCurve's constructor: its cut points (+infinity where a lane has fewer), sorted by a
// network, each interval up to top speed labelled by the kind at its midpoint, neighbours of
// one kind merged.
[[gnu::always_inline]] inline LaneCurve common_curve(const LanePhysicalConstants& q) noexcept {
  LaneCurve out;
  out.stall = drive_torque(q, q.kt * 0.0);
  out.moves = min_of(out.stall, q.tau_limit) - q.rolling_torque > 0.0;
  const V top = speed_where_current_falls_to(q, q.balance);
  out.top_speed = select(out.moves, top, V{});
  constexpr std::size_t kCuts = 5;
  V cut[kCuts];
  const auto cut_at_emf = [&](V emf, M given) {
    const V omega = emf / q.kt;
    return select(given & (omega > 0.0) & (omega < top), omega, broadcast(kInf));
  };
  const M battery = q.has_battery_limit;
  cut[0] = cut_at_emf(q.volts - q.phase_limit * q.series_resistance, q.kt == q.kt);
  cut[1] = cut_at_emf(
      (q.battery_power - q.motor_resistance * q.phase_limit * q.phase_limit) / q.phase_limit,
      battery & (q.phase_limit > 0.0));
  cut[2] = cut_at_emf(q.volts - q.battery_limit * q.series_resistance, battery);
  cut[3] = cut_at_emf(q.volts - (q.volts - q.sag_resistance * q.battery_limit) / q.sag_resistance *
                                    q.series_resistance,
                      battery & (q.sag_resistance > 0.0));
  const V traction_end = speed_where_current_falls_to(q, q.traction_current);
  cut[4] = select((traction_end > 0.0) & (traction_end < top), traction_end, broadcast(kInf));
  physical_formulas::sort_cuts(cut);

  // Interval i ends at cut i, or at top speed past a lane's cuts (sorted, so a prefix); it starts
  // where interval i - 1 ends, which is where the plain path's last taken interval ends (a
  // skipped one, a repeated cut, ends where it starts). The kinds at the midpoints do not depend
  // on one another; only the runs of one kind are merged in order (a third is not common).
  V end[kCuts + 1];
  std::size_t intervals = 1;
  for (std::size_t i = 0; i < kCuts; ++i) {
    const M is_cut = cut[i] <= kLargest;
    end[i] = select(is_cut, cut[i], top);
    if (any_of(is_cut)) intervals = i + 2;
  }
  end[kCuts] = top;
  V kinds[kCuts + 1];
  for (std::size_t i = 0; i < intervals; ++i) {
    const V start = i > 0 ? end[i - 1] : V{};
    kinds[i] = segment_kind(q, q.kt * (0.5 * (start + end[i])));
  }
  V runs{};
  V kind0{}, end0{}, kind1{};
  M unusual{};
  for (std::size_t i = 0; i < intervals; ++i) {
    const V kind = kinds[i];
    const M takes = end[i] > (i > 0 ? end[i - 1] : V{});
    const M first = takes & (runs == 0.0);
    const M same = takes & (((runs == 1.0) & (kind == kind0)) | ((runs == 2.0) & (kind == kind1)));
    const M next = takes & ~first & ~same;
    unusual |= next & (runs == 2.0);
    kind0 = select(first, kind, kind0);
    end0 = select(first | (same & (runs == 1.0)), end[i], end0);
    kind1 = select(next & (runs == 1.0), kind, kind1);
    runs = select(first | next, runs + 1.0, runs);
  }
  out.has_flat = (runs == 2.0) & ((kind0 == kTraction) | (kind0 == kPhase));
  out.flat_end = end0;
  out.flat_kind = kind0;
  const M full_duty_only = (runs == 1.0) & (kind0 == kFullDuty);
  out.common = out.moves & ~unusual & ((out.has_flat & (kind1 == kFullDuty)) | full_duty_only);
  return out;
}

// PhysicalMotion's phases on the common curve: an optional flat phase at constant acceleration
// alpha up to flat_end, then the exponential approach to omega_target that never ends.
struct LanePhysicalMotion {
  V alpha, flat_time, flat_angle, exp_omega_start, omega_target, time_constant;
  M has_flat, flat_is_traction, common;
};

[[gnu::always_inline]] inline LanePhysicalMotion physical_motion(const LanePhysicalConstants& q,
                                                                 const LaneCurve& curve) noexcept {
  LanePhysicalMotion m;
  m.has_flat = curve.has_flat;
  m.flat_is_traction = curve.flat_kind == kTraction;
  const V torque =
      select(m.flat_is_traction, q.tau_limit - q.rolling_torque,
             q.torque_per_amp * (q.phase_limit - q.no_load_current) - q.rolling_torque);
  m.alpha = torque / q.inertia;
  const V duration = (curve.flat_end - 0.0) / m.alpha;
  m.flat_time = select(m.has_flat, duration, V{});
  m.flat_angle =
      select(m.has_flat, 0.0 + 0.0 * duration + 0.5 * m.alpha * duration * duration, V{});
  m.exp_omega_start = select(m.has_flat, curve.flat_end, V{});
  m.omega_target = (q.volts - q.series_resistance * q.balance) / q.kt;
  m.time_constant = q.inertia * q.series_resistance / (q.torque_per_amp * q.kt);
  const M flat_moves = (torque > 0.0) & (duration != kInf);
  m.common = curve.common & (~m.has_flat | flat_moves) & (m.omega_target > m.exp_omega_start);
  return m;
}

// PhysicalMotion::time_to_distance (before compute_physical_metrics' cut at total_time_s).
[[gnu::always_inline]] inline V physical_time_to_distance(const LanePhysicalConstants& q,
                                                          const LanePhysicalMotion& m,
                                                          const LaneSettings& s) noexcept {
  if (s.distance_m != s.distance_m) return broadcast(kNaN);  // no distance asked for
  if (!(s.distance_m > 0.0)) return V{};
  const V angle = s.distance_m / q.k;
  const M flat = m.has_flat & (angle <= m.flat_angle);
  const V flat_remaining = angle - 0.0;
  const V root = sqrt(0.0 * 0.0 + 2.0 * m.alpha * flat_remaining);
  const V in_flat = 0.0 + 2.0 * flat_remaining / (0.0 + root);
  const V remaining = angle - m.flat_angle;
  const V beta = (m.omega_target - m.exp_omega_start) / m.omega_target;
  const V a = remaining / (m.time_constant * m.omega_target);
  const V u = solve_exponential_time(m.common & ~flat, beta, a);
  const V in_exponential = m.flat_time + m.time_constant * u;
  return select(flat, in_flat, in_exponential);
}

// The exponential phase's speed tau into it (straight_phase::exponential_speed).
[[gnu::always_inline]] inline V exponential_speed(const LanePhysicalMotion& m, V tau) noexcept {
  return m.omega_target -
         (m.omega_target - m.exp_omega_start) * portable_exp(-tau / m.time_constant);
}

// PhysicalMotion::motor_speed_at(t).
[[gnu::always_inline]] inline V physical_speed_at(const LanePhysicalMotion& m, double t) noexcept {
  const M flat = m.has_flat & ~(t >= m.flat_time);
  const V in_flat = 0.0 + m.alpha * (t - 0.0);
  return select(flat, in_flat, exponential_speed(m, t - m.flat_time));
}

// One ESC's share of a phase (sprint_integrals.cpp's PhaseCost).
struct LaneCost {
  V charge, heat, peak;
};

// pack_draw_at_power's I_b.
[[gnu::always_inline]] inline V esc_current_at_power(const LanePhysicalConstants& q,
                                                     V power) noexcept {
  const V root = sqrt(max_of(q.volts * q.volts - 4.0 * q.sag_resistance * power, V{}));
  return sprint_formulas::esc_current(power, q.volts, root);
}

// full_duty_pack_draw(omega)'s I_b: the phase current min(I_avail, I_T) at back-EMF k_t omega,
// passed through (or below the pack's maximum-power point, the power balance's smaller root).
[[gnu::always_inline]] inline V full_duty_esc_current_at(const LanePhysicalConstants& q,
                                                         V omega) noexcept {
  const V emf = q.kt * omega;
  const V i1 = physical_formulas::full_duty_current(q.volts, emf, q.series_resistance);
  const V i3 = battery_limited_current(q, q.kt * omega);
  const V available = physical_formulas::available_current(i1, q.phase_limit, i3);
  const V phase = min_of(available, q.traction_current);
  const V smaller_root = esc_current_at_power(q, phase * (emf + phase * q.motor_resistance));
  return sprint_formulas::full_duty_esc_current(phase, smaller_root, q.volts, q.sag_resistance);
}

// flat_cost: the phase current constant, from rest to omega1 in tau.
[[gnu::always_inline]] inline LaneCost flat_cost(const LanePhysicalConstants& q, V current,
                                                 V omega1, V tau) noexcept {
  const V v = q.volts;
  const V sag = q.sag_resistance;
  const V p0 = current * (q.kt * 0.0 + current * q.motor_resistance);
  const V p1 = current * (q.kt * omega1 + current * q.motor_resistance);
  const V r0 = sqrt(max_of(v * v - 4.0 * sag * p0, V{}));
  const V r1 = sqrt(max_of(v * v - 4.0 * sag * p1, V{}));
  LaneCost cost;
  cost.heat = current * current * q.motor_resistance * tau;
  cost.peak =
      max_of(sprint_formulas::esc_current(p0, v, r0), sprint_formulas::esc_current(p1, v, r1));
  const V sagging = sprint_formulas::flat_sagging_charge(v, sag, p0, p1, r0, r1, tau);
  const V at_maximum_power = sprint_formulas::charge_at_maximum_power(v, sag, tau);
  const V no_sag = sprint_formulas::flat_charge_without_sag(v, p0, p1, tau);
  cost.charge = select(sag == 0.0, no_sag, select(r0 + r1 > 0.0, sagging, at_maximum_power));
  return cost;
}

// full_duty_cost: I_b = I_p, from flat_end (or rest) on for tau.
[[gnu::always_inline]] inline LaneCost full_duty_cost(const LanePhysicalConstants& q,
                                                      const LanePhysicalMotion& m, V tau) noexcept {
  const V balance = q.balance;
  const V j0 = q.kt / q.series_resistance * (m.omega_target - m.exp_omega_start);
  const V t_c = m.time_constant;
  const V g1 = -portable_expm1(-tau / t_c);
  const V g2 = -portable_expm1(-2.0 * tau / t_c);
  LaneCost cost;
  cost.heat = sprint_formulas::full_duty_heat(q.motor_resistance, balance, j0, t_c, tau, g1, g2);
  cost.charge = sprint_formulas::full_duty_charge(balance, j0, t_c, tau, g1);
  cost.peak = max_of(full_duty_esc_current_at(q, m.exp_omega_start),
                     full_duty_esc_current_at(q, exponential_speed(m, tau)));
  return cost;
}

// The physical model's results, one vector per metric.
struct LanePhysicalResults {
  V metric[kMetricCount];
  M covered;
};

[[gnu::always_inline]] inline V& at(LanePhysicalResults& r, Metric m) {
  return r.metric[static_cast<std::size_t>(m)];
}

// sprint_totals over [0, t_end], then sprint_totals_of_esc and sprint_metrics.
[[gnu::always_inline]] inline void sprint_metrics(const LanePhysicalConstants& q,
                                                  const LanePhysicalDesigns& p,
                                                  const LanePhysicalMotion& m, V t_end,
                                                  LanePhysicalResults& r) noexcept {
  const V flat_tau = max_of(V{}, min_of(m.flat_time, t_end - 0.0));
  const V current = select(m.flat_is_traction, q.traction_current, q.phase_limit);
  const LaneCost flat = flat_cost(q, current, 0.0 + m.alpha * flat_tau, flat_tau);
  // The exponential phase: the first, or after a flat phase that ends before t_end.
  const M has_exponential = ~m.has_flat | (m.flat_time < t_end);
  const V exp_tau = max_of(V{}, min_of(broadcast(kInf), t_end - m.flat_time));
  const LaneCost exponential = full_duty_cost(q, m, exp_tau);
  V charge = select(m.has_flat, 0.0 + flat.charge, V{});
  V heat = select(m.has_flat, 0.0 + flat.heat, V{});
  V peak = select(m.has_flat, max_of(V{}, flat.peak), V{});
  charge = select(has_exponential, charge + exponential.charge, charge);
  heat = select(has_exponential, heat + exponential.heat, heat);
  peak = select(has_exponential, max_of(peak, exponential.peak), peak);
  const V charge_c = q.motors_on_pack * charge;
  at(r, Metric::peak_battery_current_a) = q.motors_on_pack * peak;
  at(r, Metric::min_battery_voltage_v) = q.volts - q.motors_on_pack * q.battery_resistance * peak;
  at(r, Metric::sprint_charge_mah) = charge_c / 3.6;  // coulombs per mAh
  at(r, Metric::sprint_energy_j) = q.volts * charge_c;
  at(r, Metric::sprint_motor_heat_j) = heat;
  at(r, Metric::sprint_temperature_rise_k) =
      select(p.heat_capacity > 0.0, heat / p.heat_capacity, broadcast(kNaN));
}

// set_geometry_metrics and curve_metrics.
[[gnu::always_inline]] inline void physical_static_metrics(const LaneDesigns& d,
                                                           const LaneConstants& c,
                                                           const LanePhysicalConstants& q,
                                                           const LaneCurve& curve,
                                                           LanePhysicalResults& r) noexcept {
  const V difference = select(c.k_front > c.k_rear, c.k_front - c.k_rear, c.k_rear - c.k_front);
  at(r, Metric::k_sys_front_m_per_rad) = c.k_front;
  at(r, Metric::k_sys_rear_m_per_rad) = c.k_rear;
  at(r, Metric::wheel_speed_mismatch_percent) = 100.0 * difference / c.k_front;
  const M has_cog = (d.cog_p >= 0.0) & (d.cog_q >= 0.0);
  const V front_share = d.cog_p / (d.cog_p + d.cog_q);
  at(r, Metric::front_normal_load_n) = select(has_cog, c.weight * front_share, broadcast(kNaN));
  at(r, Metric::rear_normal_load_n) =
      select(has_cog, c.weight * (1.0 - front_share), broadcast(kNaN));
  for (std::size_t i = kFirstBeltMetric; i < kMetricCount; ++i) r.metric[i] = broadcast(kNaN);
  const V stall = curve.stall;
  at(r, Metric::top_speed_mph) = q.k * curve.top_speed / units::kMetresPerSecondPerMph;
  at(r, Metric::stall_torque_nm) = stall;
  at(r, Metric::traction_limit_torque_nm) = q.tau_limit;
  at(r, Metric::traction_ratio) = stall / q.tau_limit;
  at(r, Metric::traction_limited_at_stall) = select(stall >= q.tau_limit, broadcast(1.0), V{});
  at(r, Metric::pushing_force_robot_n) = 2.0 * min_of(stall, q.tau_limit) / q.k;
  at(r, Metric::max_accel_g) = max_of(min_of(stall, q.tau_limit) - q.rolling_torque, V{}) * q.k /
                               q.inertia / units::kStandardGravity;
  at(r, Metric::traction_current_limit_a) = q.traction_current;
}

// The results transposed back into one Metrics per design: whole 8x8 blocks of metrics and the
// few more; returns the lanes not covered, bit l for lane l.
[[gnu::always_inline]] inline unsigned scatter(LanePhysicalResults& r, std::size_t count,
                                               Metrics* out) noexcept {
  constexpr std::size_t kBlocks = kMetricCount / kLaneCount;
  V block[kBlocks][kLaneCount];
  for (std::size_t b = 0; b < kBlocks; ++b) {
    for (std::size_t m = 0; m < kLaneCount; ++m) block[b][m] = r.metric[b * kLaneCount + m];
    transpose(block[b]);
  }
  constexpr std::size_t kRest = kMetricCount - kBlocks * kLaneCount;
  double rest[kRest][kLaneCount];
  for (std::size_t i = 0; i < kRest; ++i) {
    std::memcpy(rest[i], &r.metric[kBlocks * kLaneCount + i], sizeof(V));
  }
  for (std::size_t l = 0; l < count; ++l) {
    for (std::size_t b = 0; b < kBlocks; ++b) {
      std::memcpy(&out[l].values[b * kLaneCount], &block[b][l], sizeof(V));
    }
    for (std::size_t i = 0; i < kRest; ++i) out[l].values[kBlocks * kLaneCount + i] = rest[i][l];
  }
  return uncovered_lanes(r.covered, count);
}

// compute_metrics' physical model on the lanes.
[[gnu::always_inline]] inline LanePhysicalResults evaluate_physical(
    const LaneFields& f, const LaneSettings& s) noexcept {
  const LaneDesigns d = spec_designs(f);
  const LanePhysicalDesigns p = physical_designs(f);
  const LaneConstants c = constants(d, s.rear_axle);
  const LanePhysicalConstants q = lane_physical_constants(d, p, c);
  const LaneCurve curve = common_curve(q);
  const LanePhysicalMotion m = physical_motion(q, curve);
  LanePhysicalResults r;
  r.covered = m.common;
  physical_static_metrics(d, c, q, curve, r);
  at(r, Metric::traction_limited_time_s) =
      select(m.has_flat & m.flat_is_traction, m.flat_time, V{});
  const V time = physical_time_to_distance(q, m, s);
  const V t_end = select(time <= s.total_time_s, time, broadcast(s.total_time_s));
  at(r, Metric::time_to_distance_s) = select(time > s.total_time_s, broadcast(kInf), time);
  at(r, Metric::speed_at_end_mph) =
      q.k * physical_speed_at(m, s.total_time_s) / units::kMetresPerSecondPerMph;
  sprint_metrics(q, p, m, t_end, r);
  return r;
}

}  // namespace

unsigned DRIVESWEEP_PHYSICAL_LANE_KERNEL(const Design* const* designs, std::size_t count,
                                         const LaneSettings& s, Metrics* out) noexcept {
  LaneFields f;
  gather(designs, count, f);
  gather_block(designs, count, kPhysicalBlockStart, f);
  LanePhysicalResults r = evaluate_physical(f, s);
  return scatter(r, count, out);
}

unsigned DRIVESWEEP_PHYSICAL_SCENARIO_LANE_KERNEL(const ScenarioLanes& batch, const LaneSettings& s,
                                                  MetricColumns& columns) noexcept {
  LaneFields f;
  gather_scenarios(batch, kDesignFieldCount, f);
  const LanePhysicalResults r = evaluate_physical(f, s);
  return store_columns(r.metric, kMetricCount, r.covered, batch.count, columns);
}

}  // namespace drivesweep::lanes
