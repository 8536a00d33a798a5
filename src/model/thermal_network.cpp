#include "drivesweep/model/thermal_network.hpp"

#include <algorithm>
#include <cmath>

namespace drivesweep {

double exponential_difference_quotient(double x, double y, double tau) noexcept {
  return exponential_difference_quotient(x, y, tau, std::exp(std::max(x, y) * tau));
}

double exponential_difference_quotient(double x, double y, double tau, double scale) noexcept {
  const double gap = std::fabs(x - y);
  if (!(gap * tau > 0.0)) return tau * scale;
  return scale * -std::expm1(-gap * tau) / gap;
}

double ExponentialLoss::at(double s) const noexcept {
  double sum = 0.0;
  for (std::size_t j = 0; j < terms; ++j) {
    sum += coefficient[j] * (decay[j] == 0.0 ? 1.0 : std::exp(-decay[j] * s));
  }
  return sum;
}

double ExponentialLoss::heat(double tau) const noexcept {
  double sum = 0.0;
  for (std::size_t j = 0; j < terms; ++j) {
    sum += coefficient[j] * (decay[j] == 0.0 ? tau : -std::expm1(-decay[j] * tau) / decay[j]);
  }
  return sum;
}

double ExponentialLoss::convolution(double rate, double tau) const noexcept {
  double sum = 0.0;
  for (std::size_t j = 0; j < terms; ++j) {
    sum += coefficient[j] * exponential_difference_quotient(rate, -decay[j], tau);
  }
  return sum;
}

// The characteristic polynomial (a + lambda)(d + e + lambda) = a d gives, with delta = a - d - e
// and s = sqrt(delta^2 + 4 a d), lambda = (-(a + d + e) +- s) / 2. Each of a + lambda and
// d + e + lambda is computed where it does not cancel and the other from their product a d; the
// slow rate is a e / lambda_fast (the product of the rates is det A = a e).
ThermalNetwork::ThermalNetwork(double winding_to_case_k_per_w, double case_to_ambient_k_per_w,
                               double winding_heat_capacity_j_per_k,
                               double case_heat_capacity_j_per_k) noexcept
    : r_wc_(winding_to_case_k_per_w),
      r_ca_(case_to_ambient_k_per_w),
      c_w_(winding_heat_capacity_j_per_k),
      c_c_(case_heat_capacity_j_per_k) {
  const double a = 1.0 / (r_wc_ * c_w_);
  const double d = 1.0 / (r_wc_ * c_c_);
  const double e = 1.0 / (r_ca_ * c_c_);
  const double delta = a - d - e;
  const double s = std::sqrt(delta * delta + 4.0 * a * d);
  double slow_plus_a = 0.0;  // a + lambda_slow >= 0
  double fast_plus_a = 0.0;  // a + lambda_fast <= 0
  if (delta >= 0.0) {
    slow_plus_a = 0.5 * (delta + s);
    fast_plus_a = a * d / (-0.5 * (delta + s));
  } else {
    slow_plus_a = a * d / (0.5 * (s - delta));
    fast_plus_a = 0.5 * (delta - s);
  }
  rate_[1] = -0.5 * (a + d + e + s);
  rate_[0] = a * e / rate_[1];
  case_share_ = {slow_plus_a / a, fast_plus_a / a};
  // V = [[1, 1], [r_0, r_1]], r_0 - r_1 = s / a: V^-1 = (a / s) [[-r_1, 1], [r_0, -1]].
  const double k = a / s;
  inverse_row_w_ = {-k * case_share_[1], k * case_share_[0]};
  inverse_row_c_ = {k, -k};
  gain_ = {inverse_row_w_[0] / c_w_, inverse_row_w_[1] / c_w_};
  time_constant_ = {-1.0 / rate_[0], -1.0 / rate_[1]};
  case_share_per_rate_ = {case_share_[0] / rate_[0], case_share_[1] / rate_[1]};
}

ThermalNetwork::State ThermalNetwork::from_rises(double winding_rise_k,
                                                 double case_rise_k) const noexcept {
  State x;
  for (std::size_t k = 0; k < kModes; ++k) {
    x.mode[k] = inverse_row_w_[k] * winding_rise_k + inverse_row_c_[k] * case_rise_k;
  }
  return x;
}

double ThermalNetwork::winding_rise(const State& x) const noexcept { return x.mode[0] + x.mode[1]; }

double ThermalNetwork::case_rise(const State& x) const noexcept {
  return case_share_[0] * x.mode[0] + case_share_[1] * x.mode[1];
}

double ThermalNetwork::winding_slope(const State& x, double loss_w) const noexcept {
  const double to_case =
      (1.0 - case_share_[0]) * x.mode[0] + (1.0 - case_share_[1]) * x.mode[1];  // w - c
  return (loss_w - to_case / r_wc_) / c_w_;
}

ThermalNetwork::State ThermalNetwork::after(const State& x, double tau,
                                            const Modes& convolution) const noexcept {
  State y;
  for (std::size_t k = 0; k < kModes; ++k) {
    y.mode[k] = std::exp(rate_[k] * tau) * x.mode[k] + gain_[k] * convolution[k];
  }
  return y;
}

ThermalNetwork::State ThermalNetwork::after(const State& x, const ExponentialLoss& loss,
                                            double tau) const noexcept {
  return after(x, tau, Modes{loss.convolution(rate_[0], tau), loss.convolution(rate_[1], tau)});
}

double ThermalNetwork::case_rise_integral(const State& from, const State& to,
                                          double heat_j) const noexcept {
  double sum = 0.0;
  for (std::size_t k = 0; k < kModes; ++k) {
    sum += case_share_per_rate_[k] * (to.mode[k] - from.mode[k] - gain_[k] * heat_j);
  }
  return sum;
}

ThermalNetwork::State ThermalNetwork::steady_state(double loss_w) const noexcept {
  return from_rises(loss_w * (r_wc_ + r_ca_), loss_w * r_ca_);
}

}  // namespace drivesweep
