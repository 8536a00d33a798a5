#pragma once
// The winding rise on a piece whose loss is a sum of exponentials, itself a sum of exponentials
// in time (match_piece_scan.cpp builds it from the piece's start).

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "drivesweep/model/thermal_network.hpp"

namespace drivesweep::match_detail {

// w(t) on a piece under the loss sum_j c_j e^(-rho_j s) from modal state y: with
// S_kj = c_j / (lambda_k + rho_j),
//   w(t) = sum_k e^(lambda_k t) (y_k + beta_k sum_j S_kj) - sum_j e^(-rho_j t) sum_k beta_k S_kj,
// a sum of exponentials sum_i a_i e^(r_i t) (rate 0: a constant), cheap to evaluate anywhere.
struct WindingSum {
  static constexpr std::size_t kMaxTerms = ThermalNetwork::kModes + ExponentialLoss::kMaxTerms;
  std::array<double, kMaxTerms> rate{}, coefficient{};
  std::size_t n = 0;

  // e^(r_i t) for each term: 1 at rate 0 or t = 0, and a square where a rate is twice an earlier
  // one (a full-duty loss decays at mu and 2 mu).
  [[nodiscard]] std::array<double, kMaxTerms> exponentials(double t) const noexcept {
    std::array<double, kMaxTerms> e{};
    for (std::size_t i = 0; i < n; ++i) {
      e[i] = 1.0;
      if (rate[i] == 0.0 || t == 0.0) continue;
      std::size_t half = 0;
      while (half < i && rate[half] * 2.0 != rate[i]) ++half;
      e[i] = half < i ? e[half] * e[half] : std::exp(rate[i] * t);
    }
    return e;
  }
  [[nodiscard]] double rise(double t) const noexcept {
    const std::array<double, kMaxTerms> e = exponentials(t);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += coefficient[i] * e[i];
    return sum;
  }
  // rise(t) and slope(t) from one set of exponentials.
  [[nodiscard]] std::array<double, 2> rise_and_slope(double t) const noexcept {
    const std::array<double, kMaxTerms> e = exponentials(t);
    double rise = 0.0, slope = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      rise += coefficient[i] * e[i];
      slope += coefficient[i] * rate[i] * e[i];
    }
    return {rise, slope};
  }
  [[nodiscard]] double slope(double t) const noexcept {
    const std::array<double, kMaxTerms> e = exponentials(t);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += coefficient[i] * rate[i] * e[i];
    return sum;
  }
  // Whether w' has at most one root, by Descartes' rule of signs for sums of exponentials (the
  // real roots of sum_i b_i e^(r_i t) are at most the sign changes of the b_i in order of r_i).
  [[nodiscard]] bool slope_turns_at_most_once() const noexcept {
    std::array<std::size_t, kMaxTerms> order{};
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    for (std::size_t i = 1; i < n; ++i) {  // in order of rate
      for (std::size_t j = i; j > 0 && rate[order[j]] < rate[order[j - 1]]; --j) {
        std::swap(order[j], order[j - 1]);
      }
    }
    int changes = 0;
    double last = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double b = coefficient[order[i]] * rate[order[i]];
      if (b == 0.0) continue;
      if (last != 0.0 && (b > 0.0) != (last > 0.0)) ++changes;
      last = b;
    }
    return changes <= 1;
  }
  // An upper bound of w on [t0, t1]: each term is monotone, so at most its larger end.
  [[nodiscard]] double bound(double t0, double t1) const noexcept {
    const std::array<double, kMaxTerms> e0 = exponentials(t0);
    const std::array<double, kMaxTerms> e1 = exponentials(t1);
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sum += std::max(coefficient[i] * e0[i], coefficient[i] * e1[i]);
    }
    return sum;
  }
};

}  // namespace drivesweep::match_detail
