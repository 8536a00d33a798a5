// The winding's extremes on one piece of a segment: its highest rise and the first time it
// reaches the limit. Most pieces need only their ends (nothing inside could matter, or bounds on
// the slope dw/dt show w monotone); the others are looked into from the slope at a few points
// and bracketed solves, now or, for a maximum that cannot reach the limit, later (WindingPeak:
// at the match's end, or once it holds its most).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "bracketed_root.hpp"
#include "match_pieces.hpp"
#include "match_winding_sum.hpp"

namespace drivesweep::match_detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Where w' has at most one root (a constant loss leaves two exponentials in w; other losses as
// WindingSum::slope_turns_at_most_once finds) the ends suffice; elsewhere the quarters too.
constexpr std::size_t kNodesOfConstantLoss = 2;
constexpr std::size_t kNodesOfOtherLoss = 5;

// A decay this close to a mode's rate (relative) leaves that pair's coefficients untrusted.
constexpr double kNearResonance = 1e-3;

struct Node {
  double tau, rise, slope;
  ThermalNetwork::State state;  // set where no WindingSum serves
  double loss_w;
};

// An upper bound of w over dt from the state x where the loss is P: the loss never rises along a
// piece (it is constant, or falls with the speed), so each mode is at most its larger end of
// e^(lambda t) y plus beta P int_0^dt e^(lambda s) ds <= beta P min(dt, -1 / lambda); decay holds
// e^(lambda_k dt).
double bound_from(const ThermalNetwork& net, const ThermalNetwork::State& x, double loss_w,
                  double dt, const ThermalNetwork::Modes& decay) noexcept {
  double sum = 0.0;
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    const double free = x.mode[k] >= 0.0 ? x.mode[k] : x.mode[k] * decay[k];
    sum += free + net.gain(k) * loss_w * std::min(dt, net.time_constant(k));
  }
  return sum;
}

double bound_from(const ThermalNetwork& net, const ThermalNetwork::State& x, double loss_w,
                  double dt) noexcept {
  return bound_from(net, x, loss_w, dt, {std::exp(net.rate(0) * dt), std::exp(net.rate(1) * dt)});
}

// Whether w is monotone over the piece, so that its ends are its extremes, from its slope alone.
// Each mode is y_k' = lambda_k y_k + beta_k P with w' = sum_k y_k', and the loss falls from P_0
// to P_1 (or is constant), so with a_k = lambda_k y_k(0) + beta_k P_0 and
// b_k = lambda_k y_k(0) + beta_k P_1 (y_k(0) the start),
//   sum_k a_k e^(lambda_k t) - G (P_0 - P_1) <= w'(t) <= sum_k b_k e^(lambda_k t) + G (P_0 - P_1),
// G = sum_k beta_k, each exponential term between its values at the ends. Under a constant loss w'
// is sum_k a_k e^(lambda_k t) itself, with at most one root: only a fall after a rise has a maximum
// inside.
bool monotone(const ThermalNetwork& net, const LossPiece& p, const ThermalNetwork::State& start,
              const PieceResponse& r) noexcept {
  double gain = 0.0, low = 0.0, high = 0.0, first = 0.0, last = 0.0;
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    const double free = net.rate(k) * start.mode[k];
    const double a = free + net.gain(k) * r.start_loss_w;
    const double b = free + net.gain(k) * r.end_loss_w;
    gain += net.gain(k);
    low += std::min(a, a * r.decay[k]);
    high += std::max(b, b * r.decay[k]);
    first += a;
    last += a * r.decay[k];
  }
  if (p.constant) return !(first > 0.0 && last < 0.0);
  const double drop = gain * (r.start_loss_w - r.end_loss_w);
  return low - drop >= 0.0 || high + drop <= 0.0;
}

// nullopt where a decay is near a mode's rate, whose coefficients would then cancel.
std::optional<WindingSum> winding_sum(const ThermalNetwork& net, const ExponentialLoss& loss,
                                      const ThermalNetwork::State& start) noexcept {
  WindingSum w;
  std::array<double, ExponentialLoss::kMaxTerms> forced{};  // sum_k beta_k S_kj
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    const double lambda = net.rate(k);
    double sum = 0.0;
    for (std::size_t j = 0; j < loss.terms; ++j) {
      const double gap = lambda + loss.decay[j];
      if (std::fabs(gap) <= kNearResonance * std::max(-lambda, loss.decay[j])) return std::nullopt;
      const double s = loss.coefficient[j] / gap;
      sum += s;
      forced[j] += net.gain(k) * s;
    }
    w.rate[w.n] = lambda;
    w.coefficient[w.n++] = start.mode[k] + net.gain(k) * sum;
  }
  for (std::size_t j = 0; j < loss.terms; ++j) {
    w.rate[w.n] = -loss.decay[j];
    w.coefficient[w.n++] = -forced[j];
  }
  return w;
}

// Looks inside a piece from `start` to `end_state` for its maxima and the limit, as scan
// describes; the loss at the start is start_loss_w.
PieceScan scan_inside(const ThermalNetwork& net, const LossPiece& p,
                      const ThermalNetwork::State& start, const ThermalNetwork::State& end_state,
                      double tau_end, double start_loss_w, double floor_rise,
                      double limit_rise) noexcept {
  const std::optional<WindingSum> sum = p.on_arc ? std::nullopt : winding_sum(net, p.loss, start);
  const auto rise_at = [&](double tau) {
    return sum ? sum->rise(tau) : net.winding_rise(advance(net, p, start, tau).state);
  };
  const auto slope_of = [&](double tau) {
    return sum ? sum->slope(tau)
               : net.winding_slope(advance(net, p, start, tau).state, loss_at(p, tau));
  };
  // The points looked at, with the maxima found between them, in order of time.
  std::array<Node, 2 * kNodesOfOtherLoss> nodes{};
  std::size_t count = 0;
  // The ends suffice where w' turns at most once.
  const bool simple = p.constant || (sum && sum->slope_turns_at_most_once());
  const std::size_t points = simple ? kNodesOfConstantLoss : kNodesOfOtherLoss;
  // On a battery arc the points are spaced in its point u, each state from the one before.
  std::array<ArcNode, kNodesOfOtherLoss> arc{};
  if (p.on_arc && !simple) arc_nodes(net, p, start, tau_end, arc.data(), points);
  for (std::size_t i = 0; i < points; ++i) {
    Node node{};
    node.tau = tau_end * static_cast<double>(i) / static_cast<double>(points - 1);
    const bool inside = i > 0 && i + 1 < points;
    if (inside && p.on_arc) {
      node.tau = arc[i].tau;
      node.state = arc[i].state;
      node.loss_w = arc[i].loss_w;
      node.rise = net.winding_rise(node.state);
      node.slope = net.winding_slope(node.state, node.loss_w);
    } else if (inside && sum) {
      const std::array<double, 2> at = sum->rise_and_slope(node.tau);
      node.rise = at[0];
      node.slope = at[1];
    } else {
      node.state = i == 0 ? start : inside ? advance(net, p, start, node.tau).state : end_state;
      node.loss_w = i == 0 ? start_loss_w : sum ? 0.0 : loss_at(p, node.tau);  // sum: not read
      node.rise = net.winding_rise(node.state);
      node.slope = sum ? sum->slope(node.tau) : net.winding_slope(node.state, node.loss_w);
    }
    const Node* left = count > 0 ? &nodes[count - 1] : nullptr;
    if (left != nullptr && left->slope > 0.0 && node.slope < 0.0) {
      // A maximum between them: solved where it could be the highest yet or reach the limit.
      const double bound = sum ? sum->bound(left->tau, node.tau)
                               : bound_from(net, left->state, left->loss_w, node.tau - left->tau);
      const double known = std::max({floor_rise, left->rise, node.rise});
      if (bound > known || bound >= limit_rise) {
        const double top = bracketed_root(slope_of, left->tau, node.tau, left->slope, node.slope);
        Node peak{};
        peak.tau = top;
        peak.rise = rise_at(top);
        nodes[count++] = peak;
      }
    }
    nodes[count++] = node;
  }
  PieceScan out{nodes[0].rise, kNaN};
  for (std::size_t i = 1; i < count; ++i) out.peak_rise = std::max(out.peak_rise, nodes[i].rise);
  if (!(nodes[0].rise < limit_rise)) return out;  // NaN: no limit; reached: before the piece
  for (std::size_t i = 1; i < count; ++i) {
    if (nodes[i].rise < limit_rise) continue;
    if (nodes[i].rise == limit_rise) {
      out.limit_tau = nodes[i].tau;
    } else {
      const auto over = [&](double t) { return rise_at(t) - limit_rise; };
      out.limit_tau = bracketed_root(over, nodes[i - 1].tau, nodes[i].tau,
                                     nodes[i - 1].rise - limit_rise, nodes[i].rise - limit_rise);
    }
    break;
  }
  return out;
}

}  // namespace

PieceScan scan(const ThermalNetwork& net, const LossPiece& p, const ThermalNetwork::State& start,
               const PieceResponse& r, const PieceStep& end, double tau_end, double floor_rise,
               double limit_rise, WindingPeak* later) noexcept {
  // Nothing inside could be the highest yet or reach the limit, or w has no maximum inside and
  // does not reach the limit: the ends are all.
  const double start_rise = net.winding_rise(start);
  const double end_rise = net.winding_rise(end.state);
  const double whole_bound = bound_from(net, start, r.start_loss_w, tau_end, r.decay);
  const bool below_limit = !(whole_bound >= limit_rise);
  if (below_limit &&
      (whole_bound <= std::max({floor_rise, start_rise, end_rise}) || monotone(net, p, start, r))) {
    return {std::max(start_rise, end_rise), kNaN};
  }
  if (later != nullptr && below_limit && !p.on_arc) {
    DeferredPiece d;
    d.piece = p;
    d.piece.motion = nullptr;  // the loss is all a piece off the arc needs
    d.start = start;
    d.end = end.state;
    d.tau_end = tau_end;
    d.bound = whole_bound;
    later->defer(net, d);
    return {std::max(start_rise, end_rise), kNaN};
  }
  return scan_inside(net, p, start, end.state, tau_end, r.start_loss_w, floor_rise, limit_rise);
}

void WindingPeak::defer(const ThermalNetwork& net, const DeferredPiece& d) {
  deferred_.push_back(d);
  if (deferred_.size() == kMaxDeferred) settle(net);
}

double WindingPeak::settled(const ThermalNetwork& net) {
  settle(net);
  return found_;
}

void WindingPeak::settle(const ThermalNetwork& net) {
  // A NaN bound (from a NaN state) is left out: it could not pass the test below (NaN > found_
  // is false), and it would break the sort's strict weak order.
  std::erase_if(deferred_, [](const DeferredPiece& d) { return std::isnan(d.bound); });
  std::sort(deferred_.begin(), deferred_.end(),
            [](const DeferredPiece& a, const DeferredPiece& b) { return a.bound > b.bound; });
  for (const DeferredPiece& d : deferred_) {
    if (!(d.bound > found_)) break;
    // As scan finds it with floor_rise the highest yet and no limit.
    found_rise(
        scan_inside(net, d.piece, d.start, d.end, d.tau_end, loss_at(d.piece, 0.0), found_, kNaN)
            .peak_rise);
  }
  deferred_.clear();
}

}  // namespace drivesweep::match_detail
