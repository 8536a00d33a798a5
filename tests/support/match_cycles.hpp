#pragma once
// The match tests' shared pieces: their duty cycle (a 16 ft sprint, a 3 s push, a half turn and a
// 2 s rest, repeated for duration_s: the match block's example cycle), a design whose winding is
// hottest inside its sprints, and a plain RK4 reference for the thermal network.

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/match.hpp"
#include "drivesweep/model/thermal_network.hpp"
#include "support/by_hand.hpp"

namespace drivesweep::test {

inline Match sprint_push_turn_rest(double duration_s) {
  using Kind = MatchSegment::Kind;
  using spec_units::kFt;
  using spec_units::kPi;
  Match m;
  m.duration_s = duration_s;
  m.cycle = {{Kind::sprint, 16 * kFt}, {Kind::push, 3.0}, {Kind::turn, kPi}, {Kind::rest, 2.0}};
  return m;
}

// A light winding tied closely to its case: a long sprint heats it while the current is high and
// cools it as the current falls near top speed, so its highest temperature is inside the sprint
// (on a full-duty phase, and with a battery limit, 0 for none, on a battery-limited arc).
inline Design light_winding_tied_to_case(double battery_limit_a) {
  Design d;
  d.speed_factor = 1.0;
  d.motor_resistance_ohm = 0.06;
  d.motor_no_load_current_a = 1.2;
  d.battery_resistance_ohm = 0.015;
  d.esc_battery_current_limit_a = battery_limit_a;
  d.motor_winding_to_case_k_per_w = 0.1;
  d.motor_case_to_ambient_k_per_w = 2.0;
  d.motor_heat_capacity_j_per_k = 5.0;
  d.motor_case_heat_capacity_j_per_k = 300.0;
  return d;
}

// The two-node network's rises and the heat taken up after tau under `loss` from the rises w0
// and c0: RK4 on C_w w' = P - (w - c) / R_wc, C_c c' = (w - c) / R_wc - c / R_ca in `steps`
// steps, Simpson for int P (a plain integration: no code of src/model but the loss's formula).
struct NetworkByRk4 {
  double winding_rise, case_rise, heat_j;
};
inline NetworkByRk4 network_by_rk4(double r_wc, double r_ca, double c_w, double c_c,
                                   const ExponentialLoss& loss, double w0, double c0, double tau,
                                   int steps) {
  auto slope = [&](double t, double w, double c, double& dw, double& dc) {
    dw = (loss.at(t) - (w - c) / r_wc) / c_w;
    dc = ((w - c) / r_wc - c / r_ca) / c_c;
  };
  double w = w0, c = c0, heat = 0.0;
  const double h = tau / steps;
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    double a1, b1, a2, b2, a3, b3, a4, b4;
    slope(t, w, c, a1, b1);
    slope(t + h / 2, w + h / 2 * a1, c + h / 2 * b1, a2, b2);
    slope(t + h / 2, w + h / 2 * a2, c + h / 2 * b2, a3, b3);
    slope(t + h, w + h * a3, c + h * b3, a4, b4);
    w += h * (a1 + 2 * a2 + 2 * a3 + a4) / 6;
    c += h * (b1 + 2 * b2 + 2 * b3 + b4) / 6;
    heat += h * (loss.at(t) + 4 * loss.at(t + h / 2) + loss.at(t + h)) / 6;
  }
  return {w, c, heat};
}

}  // namespace drivesweep::test
