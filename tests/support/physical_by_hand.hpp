#pragma once
// The physical model (docs/physical-model.md, "Equations") written out again for the tests, from
// the document and independently of src/model: the available phase current as the least of its
// three pieces at a given speed, the torques, the currents drawn from the pack, a plain RK4
// integration of I_eq d(omega)/dt = tau_net from rest, an adaptive quadrature, and random
// physical designs.

#include <cstdint>
#include <functional>
#include <vector>

#include "drivesweep/model/design.hpp"

namespace drivesweep::test {

class PhysicalByHand {
 public:
  explicit PhysicalByHand(const Design& d);  // front axle

  double k = 0;       // K_sys, m/rad
  double kt = 0;      // k_t, N m/A and V s/rad
  double n = 0;       // motors per side
  double motors = 0;  // M = 2n on the pack
  double v_oc = 0;    // V
  double r_m = 0;     // ohm
  double r_b = 0;     // ohm
  double i_lim = 0;   // A
  double b = 0;       // A per ESC; 0: none
  double i_0 = 0;     // A
  double eta = 0;
  double tau_limit = 0;  // mu m g K
  double tau_rr = 0;     // C_rr m g K
  double inertia = 0;    // m K^2 + pulleys + n rotors

  [[nodiscard]] double available_current(double omega) const;  // max(0, min(I_1, I_lim, I_3))
  [[nodiscard]] double drive_torque(double omega) const;
  [[nodiscard]] double net_torque(double omega) const;
  [[nodiscard]] double phase_current(double omega) const;  // ideal traction control
  // I_b: I_p at full duty (piece 'f'), else the power balance's smaller root.
  [[nodiscard]] double esc_current(double omega) const;
  // Which piece is the least at omega: 't' traction-limited, 'p' phase limit, 'f' full duty,
  // 'b' battery limit.
  [[nodiscard]] char piece_at(double omega) const;
};

// A plain RK4 integration of (omega, angle) with a fixed step h from rest.
struct Rk4Sprint {
  double time_to_distance_s = 0;  // +infinity when not reached by t_end
  double speed_at_end_m_per_s = 0;
  double distance_at_end_m = 0;
  // The pieces the motion passed through, in order, until it reached the distance.
  std::vector<char> pieces;
};
[[nodiscard]] Rk4Sprint rk4_sprint(const PhysicalByHand& model, double distance_m, double t_end_s,
                                   double h_s);

// int_a^b f by adaptive Gauss-Kronrod (7-15) quadrature, bisecting each panel until its error
// estimate is within its share of `tolerance` (absolute), or is 2^-30 of [a, b] wide.
[[nodiscard]] double adaptive_integral(const std::function<double(double)>& f, double a, double b,
                                       double tolerance);
// The same to `relative` of the integral (a first, coarse pass gives its size).
[[nodiscard]] double relative_integral(const std::function<double(double)>& f, double a, double b,
                                       double relative);

// Physical designs drawn from wide ranges (every parameter, one or two motors, with and without
// a battery limit), each meeting its rules; the same for the same seed.
[[nodiscard]] std::vector<Design> random_physical_designs(std::uint64_t seed, std::size_t count);

}  // namespace drivesweep::test
