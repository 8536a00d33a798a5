#include "drivesweep/fit/fit_statistics.hpp"

#include <cmath>
#include <limits>

namespace drivesweep {
namespace {

// Central-difference step: this share of a parameter's plausible range (seconds for offsets).
constexpr double kStepShare = 1e-5;
constexpr double kOffsetStepS = 1e-5;
// A pivot below this (on the unit-diagonal scaling) is a direction the data does not see.
constexpr double kSingularPivot = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The standard normal's 99th percentile.
constexpr double kNormal99 = 2.326347874040841;

double step_of(const FitProblem& p, std::size_t i) {
  if (i >= p.free().size()) return kOffsetStepS;
  const FreeParameter& f = p.free()[i];
  const ValueRange plausible = f.info->plausible;
  const double width =
      plausible.max > plausible.min ? plausible.max - plausible.min : f.bounds.max - f.bounds.min;
  return kStepShare * width;
}

}  // namespace

std::vector<std::vector<double>> residual_jacobian(const FitProblem& problem,
                                                   std::span<const double> x) {
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  std::vector<std::vector<double>> columns;
  std::vector<double> point(x.begin(), x.end()), up, down;
  for (std::size_t i = 0; i < point.size(); ++i) {
    const double h = step_of(problem, i);
    const double a = std::max(lo[i], x[i] - h), b = std::min(hi[i], x[i] + h);
    point[i] = b;
    const bool up_ok = problem.residuals(point, up);
    point[i] = a;
    const bool down_ok = problem.residuals(point, down);
    point[i] = x[i];
    std::vector<double> col(problem.residual_count(), 0.0);
    if (up_ok && down_ok && b > a) {
      for (std::size_t k = 0; k < col.size(); ++k) col[k] = (up[k] - down[k]) / (b - a);
    }
    columns.push_back(std::move(col));
  }
  return columns;
}

std::vector<std::vector<double>> invert_normal_matrix(std::vector<std::vector<double>> a) {
  const std::size_t n = a.size();
  std::vector<double> scale(n);
  for (std::size_t i = 0; i < n; ++i) scale[i] = a[i][i] > 0.0 ? 1.0 / std::sqrt(a[i][i]) : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) a[i][j] *= scale[i] * scale[j];
  }
  // Gauss-Jordan in place, pivoting on the diagonal (the matrix is symmetric).
  std::vector<std::vector<double>> inv(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i) inv[i][i] = 1.0;
  std::vector<bool> seen(n, true);
  for (std::size_t k = 0; k < n; ++k) {
    const double pivot = a[k][k];
    if (!(pivot > kSingularPivot) || scale[k] == 0.0) {
      seen[k] = false;
      for (std::size_t j = 0; j < n; ++j) {
        a[k][j] = a[j][k] = 0.0;
        inv[k][j] = inv[j][k] = 0.0;
      }
      continue;
    }
    for (std::size_t j = 0; j < n; ++j) {
      a[k][j] /= pivot;
      inv[k][j] /= pivot;
    }
    for (std::size_t r = 0; r < n; ++r) {
      if (r == k || a[r][k] == 0.0) continue;
      const double f = a[r][k];
      for (std::size_t j = 0; j < n; ++j) {
        a[r][j] -= f * a[k][j];
        inv[r][j] -= f * inv[k][j];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (!seen[i] || !seen[j]) {
        inv[i][j] = i == j ? kInf : kNaN;
      } else {
        inv[i][j] *= scale[i] * scale[j];
      }
    }
  }
  return inv;
}

FitStatistics fit_statistics(const FitProblem& problem, std::span<const double> x) {
  FitStatistics out;
  const std::vector<std::vector<double>> j = residual_jacobian(problem, x);
  const std::size_t p = j.size();
  std::vector<std::vector<double>> normal(p, std::vector<double>(p, 0.0));
  for (std::size_t a = 0; a < p; ++a) {
    for (std::size_t b = 0; b <= a; ++b) {
      double sum = 0.0;
      for (std::size_t k = 0; k < j[a].size(); ++k) sum += j[a][k] * j[b][k];
      normal[a][b] = normal[b][a] = sum;
    }
    out.sensitivity.push_back(std::sqrt(normal[a][a]));
  }
  out.column_cosine.assign(p, std::vector<double>(p, kNaN));
  for (std::size_t a = 0; a < p; ++a) {
    for (std::size_t b = 0; b < p; ++b) {
      const double norms = out.sensitivity[a] * out.sensitivity[b];
      if (norms > 0.0) out.column_cosine[a][b] = normal[a][b] / norms;
    }
  }
  std::vector<double> r;
  (void)problem.residuals(x, r);
  double ssr = 0.0;
  for (double v : r) ssr += v * v;
  const std::size_t n = problem.residual_count();
  out.residual_variance = n > p ? ssr / static_cast<double>(n - p) : kNaN;
  const std::vector<std::vector<double>> inv = invert_normal_matrix(normal);
  out.correlation.assign(p, std::vector<double>(p, kNaN));
  for (std::size_t a = 0; a < p; ++a) {
    out.standard_error.push_back(std::sqrt(out.residual_variance * inv[a][a]));
  }
  for (std::size_t a = 0; a < p; ++a) {
    for (std::size_t b = 0; b < p; ++b) {
      if (std::isfinite(inv[a][a]) && std::isfinite(inv[b][b])) {
        out.correlation[a][b] = a == b ? 1.0 : inv[a][b] / std::sqrt(inv[a][a] * inv[b][b]);
      }
    }
  }
  std::vector<double> predicted;
  (void)problem.predict(x, predicted);
  for (std::size_t l = 0; l < problem.logs().size(); ++l) {
    for (std::size_t c = 0; c < problem.logs()[l].channels.size(); ++c) {
      ChannelFit fit{l, c, 0, 0.0, 0.0, problem.weight(l, c)};
      double sum = 0.0, ss_res = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const FitSample& s = problem.samples()[i];
        if (s.log != l || s.channel != c) continue;
        ++fit.samples;
        sum += s.value;
        ss_res += (s.value - predicted[i]) * (s.value - predicted[i]);
      }
      if (fit.samples == 0) continue;
      const double mean = sum / static_cast<double>(fit.samples);
      double ss_tot = 0.0;
      for (const FitSample& s : problem.samples()) {
        if (s.log == l && s.channel == c) ss_tot += (s.value - mean) * (s.value - mean);
      }
      fit.rmse = std::sqrt(ss_res / static_cast<double>(fit.samples));
      fit.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : kNaN;
      out.channels.push_back(fit);
    }
  }
  return out;
}

double chi_square_99th_percentile(std::size_t k) noexcept {
  const double a = 2.0 / (9.0 * static_cast<double>(k));
  return static_cast<double>(k) * std::pow(1.0 - a + kNormal99 * std::sqrt(a), 3.0);
}

}  // namespace drivesweep
