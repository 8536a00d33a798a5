#include "support/match_by_hand.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/by_hand.hpp"
#include "support/physical_by_hand.hpp"

namespace drivesweep::test {
namespace {

using namespace spec_units;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBisections = 100;

struct Y {
  double omega = 0, angle = 0, w = 0, c = 0, charge = 0, loss = 0, case_integral = 0;
};

Y add(const Y& y, const Y& k, double h) {
  return {y.omega + h * k.omega,
          y.angle + h * k.angle,
          y.w + h * k.w,
          y.c + h * k.c,
          y.charge + h * k.charge,
          y.loss + h * k.loss,
          y.case_integral + h * k.case_integral};
}

// One segment's physics: a motion on `model` (a sprint or a turn), or a constant loss and pack
// current (a push, a rest).
struct Physics {
  const PhysicalByHand* model = nullptr;
  double loss_w = 0, pack_current_a = 0;
  double r_wc = 0, r_ca = 0, c_w = 0, c_c = 0;

  double loss(double omega) const {
    if (model == nullptr) return loss_w;
    const double i = model->phase_current(omega);
    return i * i * model->r_m;
  }
  double winding_slope(const Y& y) const { return (loss(y.omega) - (y.w - y.c) / r_wc) / c_w; }
  Y derivative(const Y& y) const {
    Y k;
    if (model != nullptr) {
      const double tau = model->net_torque(y.omega);
      k.omega = y.omega <= 0.0 && tau < 0.0 ? 0.0 : tau / model->inertia;
      k.angle = y.omega;
      k.charge = model->motors * model->esc_current(y.omega);
    } else {
      k.charge = pack_current_a;
    }
    const double p = loss(y.omega);
    k.w = (p - (y.w - y.c) / r_wc) / c_w;
    k.c = ((y.w - y.c) / r_wc - y.c / r_ca) / c_c;
    k.loss = p;
    k.case_integral = y.c;
    return k;
  }
  Y rk4(const Y& y, double h) const {
    const Y k1 = derivative(y);
    const Y k2 = derivative(add(y, k1, 0.5 * h));
    const Y k3 = derivative(add(y, k2, 0.5 * h));
    const Y k4 = derivative(add(y, k3, h));
    Y out = y;
    out.omega += h * (k1.omega + 2 * k2.omega + 2 * k3.omega + k4.omega) / 6;
    out.angle += h * (k1.angle + 2 * k2.angle + 2 * k3.angle + k4.angle) / 6;
    out.w += h * (k1.w + 2 * k2.w + 2 * k3.w + k4.w) / 6;
    out.c += h * (k1.c + 2 * k2.c + 2 * k3.c + k4.c) / 6;
    out.charge += h * (k1.charge + 2 * k2.charge + 2 * k3.charge + k4.charge) / 6;
    out.loss += h * (k1.loss + 2 * k2.loss + 2 * k3.loss + k4.loss) / 6;
    out.case_integral +=
        h * (k1.case_integral + 2 * k2.case_integral + 2 * k3.case_integral + k4.case_integral) / 6;
    return out;
  }
};

// The largest step in (0, h] whose end still satisfies `before` (which the start does), to the
// bisection's last bit, and the smallest that does not.
template <class F>
double crossing(F before, double h) {
  double lo = 0.0, hi = h;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (before(mid) ? lo : hi) = mid;
  }
  return hi;
}

struct Tracker {
  double peak = 0;
  double limit_rise = kNaN;  // NaN: none, or found
  double limit_time = kNaN;
};

// Integrates one segment from y over at most `time_limit` (and, for a motion, until the angle
// reaches `target_angle`). Returns the time it ran; `reached` says whether the angle did.
double integrate(const Physics& ph, Y& y, double time_limit, double target_angle, double h_nominal,
                 double t_match, Tracker& track, bool& reached) {
  reached = false;
  double t = 0.0;
  while (t < time_limit && !reached) {
    double h = std::min(h_nominal, time_limit - t);
    Y next = ph.rk4(y, h);
    if (ph.model != nullptr) {
      const char piece = ph.model->piece_at(y.omega);
      if (ph.model->piece_at(next.omega) != piece) {
        h = crossing([&](double s) { return ph.model->piece_at(ph.rk4(y, s).omega) == piece; }, h);
        next = ph.rk4(y, h);
      }
      if (next.angle >= target_angle) {
        h = crossing([&](double s) { return ph.rk4(y, s).angle < target_angle; }, h);
        next = ph.rk4(y, h);
        reached = true;
      }
    }
    track.peak = std::max(track.peak, next.w);
    if (ph.winding_slope(y) > 0.0 && ph.winding_slope(next) <= 0.0) {
      const double top =
          crossing([&](double s) { return ph.winding_slope(ph.rk4(y, s)) > 0.0; }, h);
      track.peak = std::max(track.peak, ph.rk4(y, top).w);
    }
    if (track.limit_rise == track.limit_rise && next.w >= track.limit_rise) {
      const double at = crossing([&](double s) { return ph.rk4(y, s).w < track.limit_rise; }, h);
      track.limit_time = t_match + t + at;
      track.limit_rise = kNaN;
    }
    y = next;
    t += h;
  }
  return t;
}

}  // namespace

MatchByHand rk4_match(const Design& d, double total_time_s, const Match& m, double h_moving_s,
                      double h_still_s) {
  MatchByHand out;
  Physics base;
  base.r_wc = d.motor_winding_to_case_k_per_w;
  base.r_ca = d.motor_case_to_ambient_k_per_w;
  base.c_w = d.motor_heat_capacity_j_per_k;
  base.c_c = d.motor_case_heat_capacity_j_per_k;
  Tracker track;
  if (d.motor_max_winding_temperature_c > 0.0) {
    track.limit_rise = d.motor_max_winding_temperature_c - d.ambient_temperature_c;
  }
  // The pivot: a = L/2, b = W_t/2, c = b / (a^2 + b^2), tau_turn = mu m g K a / sqrt(a^2 + b^2),
  // m_t = J c^2 / 2 with J = W (L^2 + W_t^2) / 12 unless given.
  const double a = d.wheelbase_in * kIn / 2.0, b = d.track_width_in * kIn / 2.0;
  const double turn_c = b / (a * a + b * b);
  const double weight_kg = d.total_weight_lb * kLb;
  const double yaw_j =
      d.yaw_inertia_kg_m2 > 0.0 ? d.yaw_inertia_kg_m2 : weight_kg * (4 * a * a + 4 * b * b) / 12.0;
  Y y;
  double t = 0.0;
  out.first_sprint_time_s = out.last_sprint_time_s = kNaN;
  for (std::size_t number = 0; t < m.duration_s; ++number) {
    const MatchSegment& seg = m.cycle[number % m.cycle.size()];
    Design hot = d;
    hot.motor_resistance_ohm =
        d.motor_resistance_ohm * (1.0 + d.motor_resistance_temperature_coefficient_per_k *
                                            (d.ambient_temperature_c + y.w - 25.0));
    PhysicalByHand model(hot);
    double target = kInf;
    if (seg.kind == MatchSegment::Kind::turn) {
      const double side_mass = weight_kg / 2.0;
      const double pulleys = model.inertia - side_mass * model.k * model.k;
      model.tau_rr += model.tau_limit * a / std::sqrt(a * a + b * b);
      model.inertia = yaw_j * turn_c * turn_c / 2.0 * model.k * model.k + pulleys;
      target = seg.amount / turn_c / model.k;
    } else if (seg.kind == MatchSegment::Kind::sprint) {
      target = seg.amount / model.k;
    }
    Physics ph = base;
    const bool moving =
        seg.kind == MatchSegment::Kind::sprint || seg.kind == MatchSegment::Kind::turn;
    if (moving) {
      if (!(model.net_torque(0.0) > 0.0)) return out;  // it never moves
      ph.model = &model;
    } else if (seg.kind == MatchSegment::Kind::push) {
      const double i = model.phase_current(0.0);
      ph.loss_w = i * i * model.r_m;
      ph.pack_current_a = model.motors * model.esc_current(0.0);
    }
    const double remaining = m.duration_s - t;
    bool reached = false;
    Y start = y;
    if (moving) {
      const double limit = std::min(total_time_s, remaining);
      const double ran = integrate(ph, y, limit, target, h_moving_s, t, track, reached);
      if (!reached) {
        if (ran >= total_time_s) return out;  // not within total_time_s
        // Cut by the match: could it have finished?
        Y probe = y;
        Tracker ignore;
        bool finishes = false;
        integrate(ph, probe, total_time_s - ran, target, h_moving_s, 0.0, ignore, finishes);
        if (!finishes) return out;
        ++out.cut_segments;
      } else if (seg.kind == MatchSegment::Kind::sprint) {
        if (out.sprints == 0) out.first_sprint_time_s = ran;
        out.last_sprint_time_s = ran;
        ++out.sprints;
      }
      t += ran;
    } else {
      const double run_for = std::min(seg.amount, remaining);
      if (run_for < seg.amount) ++out.cut_segments;
      t += integrate(ph, y, run_for, kInf, h_still_s, t, track, reached);
    }
    y.omega = 0.0;  // every segment ends at rest
    y.angle = 0.0;
    (void)start;
  }
  out.reachable = true;
  out.peak_winding_c = d.ambient_temperature_c + track.peak;
  out.end_winding_c = d.ambient_temperature_c + y.w;
  out.end_case_c = d.ambient_temperature_c + y.c;
  out.charge_mah = y.charge / 3.6;
  out.energy_j = d.battery_voltage_v * y.charge;
  out.winding_limit_time_s = track.limit_time;
  out.winding_loss_j = y.loss;
  out.heat_to_ambient_j = y.case_integral / d.motor_case_to_ambient_k_per_w;
  return out;
}

double rk4_time_to_rise(const Design& d, double loss_w, double rise, double h_s) {
  Physics ph;
  ph.loss_w = loss_w;
  ph.r_wc = d.motor_winding_to_case_k_per_w;
  ph.r_ca = d.motor_case_to_ambient_k_per_w;
  ph.c_w = d.motor_heat_capacity_j_per_k;
  ph.c_c = d.motor_case_heat_capacity_j_per_k;
  Y y;
  double t = 0.0;
  for (long i = 0; i < 100000000L; ++i) {
    const Y next = ph.rk4(y, h_s);
    if (next.w >= rise) {
      return t + crossing([&](double s) { return ph.rk4(y, s).w < rise; }, h_s);
    }
    y = next;
    t += h_s;
  }
  return kInf;
}

}  // namespace drivesweep::test
