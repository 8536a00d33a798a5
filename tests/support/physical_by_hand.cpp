#include "support/physical_by_hand.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "support/by_hand.hpp"

namespace drivesweep::test {

using namespace spec_units;

PhysicalByHand::PhysicalByHand(const Design& d) {
  const double m = d.total_weight_lb / 2.0 * kLb;
  const double gr_f = d.gearbox_reduction * (d.front_pulley_teeth / d.front_motor_pulley_teeth);
  const double gr_b = d.gearbox_reduction * (d.rear_pulley_teeth / d.rear_motor_pulley_teeth);
  k = d.front_wheel_diameter_in / 2.0 * kIn / gr_f;
  kt = 60.0 / (2.0 * kPi * d.motor_kv_rpm_per_volt);
  n = d.motors_per_side;
  motors = 2.0 * n;
  v_oc = d.battery_voltage_v;
  r_m = d.motor_resistance_ohm;
  r_b = d.battery_resistance_ohm;
  i_lim = d.current_limit_a;
  b = d.esc_battery_current_limit_a;
  i_0 = d.motor_no_load_current_a;
  eta = d.drivetrain_efficiency;
  tau_limit = d.friction_coefficient * m * kG * k;
  tau_rr = d.rolling_resistance_coefficient * m * kG * k;
  inertia = m * k * k + d.front_pulley_inertia_kg_m2 / (gr_f * gr_f) +
            d.rear_pulley_inertia_kg_m2 / (gr_b * gr_b) + n * d.rotor_inertia_kg_m2;
}

double PhysicalByHand::available_current(double omega) const {
  const double e = kt * omega;
  double least = std::min((v_oc - e) / (r_m + motors * r_b), i_lim);
  if (b > 0.0) {
    const double p = (v_oc - motors * r_b * b) * b;
    least = std::min(least, (-e + std::sqrt(e * e + 4.0 * r_m * p)) / (2.0 * r_m));
  }
  return std::max(least, 0.0);
}

double PhysicalByHand::drive_torque(double omega) const {
  return n * eta * kt * std::max(available_current(omega) - i_0, 0.0);
}

double PhysicalByHand::net_torque(double omega) const {
  return std::min(drive_torque(omega), tau_limit) - tau_rr;
}

double PhysicalByHand::phase_current(double omega) const {
  const double tau = std::min(drive_torque(omega), tau_limit);
  return std::min(available_current(omega), tau / (n * eta * kt) + i_0);
}

// At full duty the ESC passes I_p through; under a limit, I_b (V - M R_b I_b) = I_p (E + I_p R_m)
// by the quadratic formula's smaller root.
double PhysicalByHand::esc_current(double omega) const {
  const double i_p = phase_current(omega);
  if (piece_at(omega) == 'f') return i_p;
  const double c = i_p * (kt * omega + i_p * r_m);
  if (r_b == 0.0) return c / v_oc;
  const double a = motors * r_b;
  return (v_oc - std::sqrt(std::max(v_oc * v_oc - 4.0 * a * c, 0.0))) / (2.0 * a);
}

char PhysicalByHand::piece_at(double omega) const {
  if (drive_torque(omega) >= tau_limit) return 't';
  const double e = kt * omega;
  char piece = 'p';
  double least = i_lim;
  const double full = (v_oc - e) / (r_m + motors * r_b);
  if (full < least) {
    piece = 'f';
    least = full;
  }
  if (b > 0.0) {
    const double p = (v_oc - motors * r_b * b) * b;
    if ((-e + std::sqrt(e * e + 4.0 * r_m * p)) / (2.0 * r_m) < least) piece = 'b';
  }
  return piece;
}

Rk4Sprint rk4_sprint(const PhysicalByHand& model, double distance_m, double t_end_s, double h) {
  const double target = distance_m / model.k;
  auto accel = [&](double omega) {
    const double tau = model.net_torque(omega);
    return omega <= 0.0 && tau < 0.0 ? 0.0 : tau / model.inertia;
  };
  Rk4Sprint out;
  out.time_to_distance_s = std::numeric_limits<double>::infinity();
  double omega = 0.0, angle = 0.0, t = 0.0;
  const auto steps = static_cast<long>(std::ceil(t_end_s / h));
  for (long i = 0; i < steps; ++i) {
    const double step = std::min(h, t_end_s - t);
    const bool before_the_distance =
        out.time_to_distance_s == std::numeric_limits<double>::infinity();
    const bool moving = model.net_torque(omega) > 0.0 || omega > 0.0;
    if (before_the_distance && moving &&
        (out.pieces.empty() || out.pieces.back() != model.piece_at(omega))) {
      out.pieces.push_back(model.piece_at(omega));
    }
    const double k1 = accel(omega);
    const double k2 = accel(omega + 0.5 * step * k1);
    const double k3 = accel(omega + 0.5 * step * k2);
    const double k4 = accel(omega + step * k3);
    const double next_omega = omega + step * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
    const double next_angle = angle + step *
                                          (omega + 2.0 * (omega + 0.5 * step * k1) +
                                           2.0 * (omega + 0.5 * step * k2) + (omega + step * k3)) /
                                          6.0;
    if (out.time_to_distance_s == std::numeric_limits<double>::infinity() && next_angle >= target &&
        target > 0.0) {
      // Cubic Hermite interpolation of the angle inside the step, solved by bisection.
      const double w1 = next_omega;
      auto angle_at = [&](double s) {
        const double x = s / step;
        const double h00 = 2 * x * x * x - 3 * x * x + 1, h10 = x * x * x - 2 * x * x + x;
        const double h01 = -2 * x * x * x + 3 * x * x, h11 = x * x * x - x * x;
        return h00 * angle + h10 * step * omega + h01 * next_angle + h11 * step * w1;
      };
      double lo = 0.0, hi = step;
      for (int j = 0; j < 200; ++j) {
        const double mid = 0.5 * (lo + hi);
        (angle_at(mid) < target ? lo : hi) = mid;
      }
      out.time_to_distance_s = t + 0.5 * (lo + hi);
    }
    omega = next_omega;
    angle = next_angle;
    t += step;
  }
  out.speed_at_end_m_per_s = model.k * omega;
  out.distance_at_end_m = model.k * angle;
  return out;
}

namespace {

// Gauss-Kronrod 7-15 (QUADPACK's qk15): the Kronrod nodes on [0, 1) of [-1, 1], their weights,
// and the weights of the Gauss points among them (the odd nodes, and 0).
constexpr double kNodes[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr double kKronrod[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kGauss[4] = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Panel {
  double kronrod, error;
};

Panel gauss_kronrod(const std::function<double(double)>& f, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  const double f0 = f(mid);
  double kronrod = kKronrod[7] * f0, gauss = kGauss[3] * f0;
  for (int i = 0; i < 7; ++i) {
    const double sum = f(mid - half * kNodes[i]) + f(mid + half * kNodes[i]);
    kronrod += kKronrod[i] * sum;
    if (i % 2 == 1) gauss += kGauss[i / 2] * sum;
  }
  return {kronrod * half, std::fabs(kronrod - gauss) * half};
}

// Bisection depth at which a panel's estimate is taken as it is: 2^-30 of the interval. Where the
// integrand has round-off noise of its own (the quadratic formula's root near a double root, at
// the pack's maximum-power point) no panel meets a tight tolerance, and this bounds the work.
constexpr int kMaxDepth = 30;

// Bisects until each panel's error estimate is within its share of the tolerance.
double adaptive(const std::function<double(double)>& f, double a, double b, double tolerance,
                double per_length, int depth) {
  const Panel p = gauss_kronrod(f, a, b);
  if (p.error <= per_length * (b - a) || depth == 0) return p.kronrod;
  const double mid = 0.5 * (a + b);
  return adaptive(f, a, mid, tolerance, per_length, depth - 1) +
         adaptive(f, mid, b, tolerance, per_length, depth - 1);
}

}  // namespace

double adaptive_integral(const std::function<double(double)>& f, double a, double b,
                         double tolerance) {
  if (!(b > a)) return 0.0;
  return adaptive(f, a, b, tolerance, tolerance / (b - a), kMaxDepth);
}

double relative_integral(const std::function<double(double)>& f, double a, double b,
                         double relative) {
  const double size =
      std::fabs(adaptive_integral(f, a, b, 1e-3 * std::fabs(gauss_kronrod(f, a, b).kronrod)));
  return adaptive_integral(f, a, b, relative * size);
}

std::vector<Design> random_physical_designs(std::uint64_t seed, std::size_t count) {
  std::mt19937_64 bits(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(bits() >> 11) * 0x1p-53;
  };
  auto whole = [&](double lo, double hi) { return std::floor(uniform(lo, hi + 1.0)); };
  std::vector<Design> out;
  for (std::size_t i = 0; i < count; ++i) {
    Design d;
    d.total_weight_lb = uniform(3.0, 60.0);
    d.friction_coefficient = uniform(0.3, 1.5);
    d.motor_kv_rpm_per_volt = uniform(400.0, 3000.0);
    d.battery_voltage_v = uniform(7.4, 30.0);
    d.current_limit_a = uniform(10.0, 250.0);
    d.drivetrain_efficiency = uniform(0.5, 1.0);
    d.gearbox_reduction = uniform(3.0, 30.0);
    d.front_wheel_diameter_in = uniform(1.5, 5.0);
    d.front_pulley_teeth = whole(12, 40);
    d.front_motor_pulley_teeth = whole(12, 40);
    d.rear_wheel_diameter_in = d.front_wheel_diameter_in + 1.0;
    d.speed_factor = 1.0;
    if (uniform(0.0, 1.0) < 0.3) d.rotor_inertia_kg_m2 = uniform(0.0, 2e-5);
    d.motor_resistance_ohm = uniform(0.005, 0.4);
    d.motor_no_load_current_a = uniform(0.0, 1.0) < 0.2 ? 0.0 : uniform(0.0, 4.0);
    d.motors_per_side = whole(1, 2);
    d.battery_resistance_ohm = uniform(0.0, 1.0) < 0.2 ? 0.0 : uniform(0.0, 0.15);
    d.rolling_resistance_coefficient = uniform(0.0, 1.0) < 0.3 ? 0.0 : uniform(0.0, 0.08);
    if (uniform(0.0, 1.0) < 0.5) {
      double b = uniform(3.0, 150.0);
      const double most =
          d.battery_voltage_v / (2.0 * d.motors_per_side * d.battery_resistance_ohm);
      if (!(b < most)) b = uniform(0.05, 0.95) * most;
      d.esc_battery_current_limit_a = b;
    }
    if (uniform(0.0, 1.0) < 0.5) d.motor_heat_capacity_j_per_k = uniform(20.0, 400.0);
    out.push_back(d);
  }
  return out;
}

}  // namespace drivesweep::test
