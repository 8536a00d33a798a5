#pragma once
// The match model (docs/match-model.md): a physical design run through a repeated duty cycle of
// sprints, pushes, pivot turns and rests, with each motor's two-node thermal network
//   C_w dT_w/dt = P(t) - (T_w - T_c) / R_wc
//   C_c dT_c/dt = (T_w - T_c) / R_wc - (T_c - T_a) / R_ca,   T_w = T_c = T_a at the start,
// P(t) = i_p(t)^2 R the winding loss, solved exactly over each segment (no time step), and the
// pack's charge; and the push and pivot-turn metrics every physical design has. Every segment
// starts and ends at rest; at the start of each, R = R_m (1 + alpha (T_w - 25 C)) is frozen for
// the whole segment (its motion, currents and losses). Pure: no I/O.

#include <cstddef>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "drivesweep/model/validation.hpp"

namespace drivesweep {

struct MatchSegment {
  enum class Kind { sprint, push, turn, rest };
  Kind kind = Kind::rest;
  // sprint: the distance in metres; push and rest: the duration in seconds; turn: the angle in
  // radians. > 0.
  double amount = 0.0;
};

struct Match {
  double duration_s = 0.0;          // > 0; the segment running then is cut there
  std::vector<MatchSegment> cycle;  // not empty; repeats until duration_s
};

// What a match does to one design. When `reachable` is false (a sprint that does not reach its
// distance, or a turn that cannot pivot or does not finish, within the simulation's total_time_s,
// even one the match's end would cut short; a design without the four thermal parameters, or a
// turn without the footprint; a match of more than 10^7 segments) every number is NaN and
// `sprints` is 0.
struct MatchOutcome {
  bool reachable = false;
  double peak_winding_c = 0;  // the highest T_w over the match, a maximum inside a segment included
  double end_winding_c = 0;   // T_w at duration_s
  double end_case_c = 0;      // T_c at duration_s
  double charge_mah = 0;      // drawn from the pack, integral M i_b dt
  double energy_j = 0;        // drawn from the cells, integral V_oc M i_b dt
  double battery_used_fraction = 0;  // charge_mah / Q; NaN without battery_capacity_mah
  int sprints = 0;                   // sprints completed (one cut by duration_s does not count)
  double first_sprint_time_s = 0;    // the first completed sprint's time; NaN when none completed
  double last_sprint_time_s = 0;     // the last completed sprint's time; NaN when none completed
  // The first time T_w reaches T_max; NaN when it never does, or without T_max.
  double winding_limit_time_s = 0;
  // Over the match: one motor's winding loss integral P dt (J), and the heat its case gave the
  // ambient air, integral (T_c - T_a) / R_ca dt (J). Their difference is
  // C_w (T_w,end - T_a) + C_c (T_c,end - T_a).
  double winding_loss_j = 0;
  double heat_to_ambient_j = 0;
};

// One moment of a match, for a time series (simulate --match-csv): within segment `segment` (its
// number from 0 over the whole match, the cycle's repeats counted), at match time t_s.
struct MatchSample {
  std::size_t segment = 0;
  MatchSegment::Kind kind = MatchSegment::Kind::rest;
  double t_s = 0;
  double winding_c = 0;
  double case_c = 0;
  double pack_current_a = 0;  // M i_b
  double charge_mah = 0;      // drawn since the match began
};

// Runs the match. With `trace`, appends the samples: each segment's start and end (two samples at
// each boundary: the one segment's end and the next one's start), and inside each segment every
// multiple of settings.time_step_s of match time. The trace stops where the match becomes
// unreachable. Preconditions: validate(d, DriveModel::physical) and match_problems(d, m) find
// nothing; settings as validate(SimulationSettings) allows.
[[nodiscard]] MatchOutcome run_match(const Design& d, const SimulationSettings& settings,
                                     const Match& m, std::vector<MatchSample>* trace = nullptr);

// The push and pivot-turn metrics of a physical design, at R_m (25 C), without a match.
struct PushTurnMetrics {
  // The push against an immovable opponent at full throttle, wheels at rest (omega = 0), with
  // ideal traction control: i_p = min(tau_drive(0), tau_limit) / (n eta k_t) + I_0, and the pack
  // current M i_b the physical model gives at omega = 0.
  double push_phase_current_a = 0;
  double push_battery_current_a = 0;
  // Pushing from T_a with R held at R(T_max), the time until T_w reaches T_max; NaN without the
  // four thermal parameters or T_max, and NaN (never) when the steady state
  // T_a + P (R_wc + R_ca) does not exceed T_max.
  double push_time_to_winding_limit_s = 0;
  // With wheelbase_in and track_width_in (else NaN): min(tau_drive(0), tau_limit) /
  // (tau_turn + tau_rr), at or below 1 when the robot cannot pivot; the pivot's top rate where its
  // net torque reaches 0 (0 when it cannot pivot); and a half turn's time from rest (+infinity
  // when it cannot pivot or does not finish within total_time_s).
  double turn_force_ratio = 0;
  double pivot_turn_rate_deg_per_s = 0;
  double pivot_180_time_s = 0;
};

// Preconditions: validate(d, DriveModel::physical) finds nothing.
[[nodiscard]] PushTurnMetrics compute_push_turn_metrics(
    const Design& d, const SimulationSettings& settings) noexcept;

// J, kg m^2: yaw_inertia_kg_m2 when given, else a uniform plate over the wheels' footprint,
// W (L^2 + W_t^2) / 12 (W in kg, L and W_t in metres). Needs the footprint when J is not given.
[[nodiscard]] double yaw_inertia(const Design& d) noexcept;

// What a design lacks for a match (checked with the design's own rules met): each of the four
// thermal parameters not given, and wheelbase_in and track_width_in when the cycle turns. Each
// problem names the parameter (value 0) and says what needs it. The match's own rules (duration
// and amounts > 0, a non-empty cycle) are the reader's.
[[nodiscard]] std::vector<RangeProblem> match_problems(const Design& d, const Match& m);

}  // namespace drivesweep
