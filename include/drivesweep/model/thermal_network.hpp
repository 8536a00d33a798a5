#pragma once
// One motor's two-node thermal network (docs/match-model.md), in rises above the ambient
// w = T_w - T_a and c = T_c - T_a:
//   C_w w' = P(t) - (w - c) / R_wc
//   C_c c' = (w - c) / R_wc - c / R_ca
// that is x' = A x + b P with A = [[-a, a], [d, -(d + e)]], a = 1 / (R_wc C_w), d = 1 / (R_wc C_c),
// e = 1 / (R_ca C_c), b = (1 / C_w, 0). A's eigenvalues are real, negative and distinct (the
// diagonal entries lie between them), so in the modal coordinates y = V^-1 x each mode is
// y_k' = lambda_k y_k + beta_k P, solved exactly: y_k(t) = e^(lambda_k t) y_k(0) + beta_k I_k(t)
// with the convolution I_k(t) = int_0^t e^(lambda_k (t - s)) P(s) ds. A loss that is a sum of
// exponentials has closed-form convolutions (ExponentialLoss); any other loss is integrated by
// the caller and handed over as I_k. Pure: no heap, no exceptions.

#include <array>
#include <cstddef>

namespace drivesweep {

// A loss over a piece of time: P(s) = sum_j coefficient[j] e^(-decay[j] s), decay[j] >= 0, W.
struct ExponentialLoss {
  static constexpr std::size_t kMaxTerms = 3;
  std::array<double, kMaxTerms> coefficient{};
  std::array<double, kMaxTerms> decay{};
  std::size_t terms = 0;

  [[nodiscard]] static ExponentialLoss constant(double loss_w) noexcept {
    ExponentialLoss p;
    p.coefficient[0] = loss_w;
    p.terms = 1;
    return p;
  }
  [[nodiscard]] double at(double s) const noexcept;      // P(s), W
  [[nodiscard]] double heat(double tau) const noexcept;  // int_0^tau P ds, J
  // int_0^tau e^(rate (tau - s)) P(s) ds, rate < 0.
  [[nodiscard]] double convolution(double rate, double tau) const noexcept;
};

// (e^(x tau) - e^(y tau)) / (x - y) for x, y <= 0, without cancellation (tau e^(x tau) at x = y).
[[nodiscard]] double exponential_difference_quotient(double x, double y, double tau) noexcept;
// The same where scale = e^(max(x, y) tau) is known.
[[nodiscard]] double exponential_difference_quotient(double x, double y, double tau,
                                                     double scale) noexcept;

class ThermalNetwork {
 public:
  static constexpr std::size_t kModes = 2;  // 0: the slow mode, 1: the fast one
  using Modes = std::array<double, kModes>;
  // The modal coordinates of a state.
  struct State {
    Modes mode{};
  };

  // Preconditions: every argument > 0 and finite.
  ThermalNetwork(double winding_to_case_k_per_w, double case_to_ambient_k_per_w,
                 double winding_heat_capacity_j_per_k, double case_heat_capacity_j_per_k) noexcept;

  [[nodiscard]] double rate(std::size_t k) const noexcept { return rate_[k]; }  // lambda_k, 1/s
  [[nodiscard]] double gain(std::size_t k) const noexcept { return gain_[k]; }  // beta_k, K/J
  // -1 / lambda_k, s.
  [[nodiscard]] double time_constant(std::size_t k) const noexcept { return time_constant_[k]; }

  [[nodiscard]] State from_rises(double winding_rise_k, double case_rise_k) const noexcept;
  [[nodiscard]] double winding_rise(const State& x) const noexcept;  // w, K
  [[nodiscard]] double case_rise(const State& x) const noexcept;     // c, K
  // dw/dt at state x under the loss P, K/s.
  [[nodiscard]] double winding_slope(const State& x, double loss_w) const noexcept;

  // The state tau after x under a loss whose convolutions over [0, tau] are I_k.
  [[nodiscard]] State after(const State& x, double tau, const Modes& convolution) const noexcept;
  // The same under an exponential-sum loss.
  [[nodiscard]] State after(const State& x, const ExponentialLoss& loss, double tau) const noexcept;
  // int c dt over a piece from `from` to `to` that took up `heat_j` of loss (each mode's
  // y' = lambda y + beta P integrated: int y = (y(tau) - y(0) - beta int P) / lambda), K s.
  [[nodiscard]] double case_rise_integral(const State& from, const State& to,
                                          double heat_j) const noexcept;
  // The steady state under a constant loss: w = P (R_wc + R_ca), c = P R_ca.
  [[nodiscard]] State steady_state(double loss_w) const noexcept;

  [[nodiscard]] double winding_to_case_k_per_w() const noexcept { return r_wc_; }
  [[nodiscard]] double case_to_ambient_k_per_w() const noexcept { return r_ca_; }
  [[nodiscard]] double winding_heat_capacity_j_per_k() const noexcept { return c_w_; }
  [[nodiscard]] double case_heat_capacity_j_per_k() const noexcept { return c_c_; }

 private:
  double r_wc_, r_ca_, c_w_, c_c_;
  Modes rate_{};                 // lambda_k < 0
  Modes gain_{};                 // beta_k >= 0
  Modes time_constant_{};        // -1 / lambda_k
  Modes case_share_per_rate_{};  // r_k / lambda_k
  Modes case_share_{};           // r_k: eigenvector k is (1, r_k), so w = sum y_k, c = sum r_k y_k
  Modes inverse_row_w_{}, inverse_row_c_{};  // V^-1 = [inverse_row_w_ | inverse_row_c_] columns
};

}  // namespace drivesweep
