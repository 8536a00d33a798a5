#include "match_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drivesweep::match_detail {
namespace {

using Kind = PhysicalMotion::Kind;
using Modes = ThermalNetwork::Modes;

// Gauss-Legendre's 8 points on [-1, 1] (the positive half; the rule is symmetric) and weights.
constexpr std::array<double, 4> kNodes{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                       0.9602898564975363};
constexpr std::array<double, 4> kWeights{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                         0.1012285362903763};
constexpr double kQuadratureTolerance = 1e-13;
// Gauss-Legendre's 4 points (the positive half) and weights, a coarser rule to check the 8-point
// one against: on an analytic integrand the 8-point rule's error is about the square of the
// 4-point one's (relative), so where the two agree to kRulesAgree the 8-point rule is taken as
// it is, its error about 1e-16; elsewhere the halving below decides.
constexpr std::array<double, 2> kCoarseNodes{0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, 2> kCoarseWeights{0.6521451548625461, 0.3478548451374538};
constexpr double kRulesAgree = 1e-8;
constexpr int kMaxHalvings = 40;

// On a battery arc at point u: the loss P = I_3^2 R = s^2 / (4 R) times dt/du's size
// time_scale (1 + q / s^2), with A = n eta k_t / (2 R), q = 4 R P_B and time_scale =
// I_eq / (2 k_t A) (battery_arc.hpp): P |dt/du| = time_scale (s^2 + q) / (4 R).
struct ArcLoss {
  const BatteryArc* arc;
  const BatteryArc::Anchor* start;
  double q, scale;  // scale = time_scale / (4 R)

  explicit ArcLoss(const PhysicalMotion& m, const PhysicalMotion::Phase& p) noexcept
      : arc(&*m.arc()), start(&p.arc_start) {
    const PhysicalConstants& c = m.curve().constants();
    const double r = c.motor_resistance_ohm;
    const double a = c.torque_per_amp_nm / (2.0 * r);
    q = 4.0 * r * c.battery_limit_power_w;
    scale = c.inertia_eq_kg_m2 / (2.0 * c.torque_constant_nm_per_a * a) / (4.0 * r);
  }
  // Each mode's integrand at u for the convolution to time tau.
  [[nodiscard]] Modes integrand(const ThermalNetwork& net, double u, double tau) const noexcept {
    const double torque = std::exp(u);  // e^u, shared by s and the time
    const double s = arc->s_at_torque(torque);
    const double weight = scale * (s * s + q);
    const double age = tau - arc->time_from(*start, u, torque);
    return {weight * std::exp(net.rate(0) * age), weight * std::exp(net.rate(1) * age)};
  }
};

template <std::size_t n>
Modes gauss_legendre(const ArcLoss& f, const ThermalNetwork& net, double lo, double hi, double tau,
                     const std::array<double, n>& nodes,
                     const std::array<double, n>& weights) noexcept {
  const double mid = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo);
  Modes sum{};
  for (std::size_t i = 0; i < n; ++i) {
    const Modes left = f.integrand(net, mid - half * nodes[i], tau);
    const Modes right = f.integrand(net, mid + half * nodes[i], tau);
    for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
      sum[k] += weights[i] * (left[k] + right[k]);
    }
  }
  for (double& x : sum) x *= half;
  return sum;
}

Modes gauss_legendre(const ArcLoss& f, const ThermalNetwork& net, double lo, double hi,
                     double tau) noexcept {
  return gauss_legendre(f, net, lo, hi, tau, kNodes, kWeights);
}

// int_lo^hi of the integrand, halving an interval until its two halves agree with it to the
// tolerance (relative to the whole's first estimate; every integrand is positive).
Modes adaptive_quadrature(const ArcLoss& f, const ThermalNetwork& net, double lo, double hi,
                          double tau) noexcept {
  struct Interval {
    double lo, hi;
    Modes estimate;
    int depth;
  };
  std::array<Interval, kMaxHalvings + 2> stack{};
  std::size_t size = 0;
  const Modes whole = gauss_legendre(f, net, lo, hi, tau);
  const Modes coarse = gauss_legendre(f, net, lo, hi, tau, kCoarseNodes, kCoarseWeights);
  bool rules_agree = true;
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    rules_agree = rules_agree && std::fabs(whole[k] - coarse[k]) <= kRulesAgree * whole[k];
  }
  if (rules_agree) return whole;
  const Modes tolerance{kQuadratureTolerance * whole[0], kQuadratureTolerance * whole[1]};
  stack[size++] = {lo, hi, whole, 0};
  Modes total{};
  while (size > 0) {
    const Interval in = stack[--size];
    const double mid = 0.5 * (in.lo + in.hi);
    const Modes left = gauss_legendre(f, net, in.lo, mid, tau);
    const Modes right = gauss_legendre(f, net, mid, in.hi, tau);
    const double scale = std::ldexp(1.0, -in.depth);  // the share of the whole's tolerance
    bool agree = true;
    for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
      agree = agree && std::fabs(left[k] + right[k] - in.estimate[k]) <= tolerance[k] * scale;
    }
    if (agree || in.depth >= kMaxHalvings || !(mid > in.lo && mid < in.hi)) {
      for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) total[k] += left[k] + right[k];
      continue;
    }
    stack[size++] = {mid, in.hi, right, in.depth + 1};
    stack[size++] = {in.lo, mid, left, in.depth + 1};
  }
  return total;
}

// The arc's point tau into the piece.
double arc_point(const LossPiece& p, double tau) noexcept {
  const PhysicalMotion::Phase& phase = (*p.motion)[p.phase];
  if (tau >= p.duration_s) return p.arc_u_end;
  return p.motion->arc()->point_after_time(phase.arc_start, tau, phase.u_end);
}

// The loss on a phase of a motion: constant (I_p^2 R) on a flat phase and at a held speed; on a
// full-duty phase, with I_p = I_n + j0 e^(-s/T), R (I_n^2 + 2 I_n j0 e^(-s/T) + j0^2 e^(-2s/T)).
// Every field of a piece written in place (no temporary: a motion's pieces are rewritten each
// time a segment is solved at a new resistance).
void set_piece(LossPiece& piece, double duration_s, bool constant, bool on_arc,
               const PhysicalMotion* motion, std::size_t phase, double pack_current_a) noexcept {
  piece.duration_s = duration_s;
  piece.constant = constant;
  piece.on_arc = on_arc;
  piece.arc_u_end = 0.0;
  piece.motion = motion;
  piece.phase = phase;
  piece.pack_current_a = pack_current_a;
}

void set_constant_loss(ExponentialLoss& loss, double loss_w) noexcept {
  loss.coefficient = {loss_w, 0.0, 0.0};
  loss.decay = {0.0, 0.0, 0.0};
  loss.terms = 1;
}

void set_phase_piece(const PhysicalMotion& motion, std::size_t i, double tau,
                     LossPiece& piece) noexcept {
  const PhysicalCurve& curve = motion.curve();
  const PhysicalConstants& c = curve.constants();
  const PhysicalMotion::Phase& p = motion[i];
  const double r = c.motor_resistance_ohm;
  switch (p.kind) {
    case Kind::constant_accel: {
      const double current =
          p.segment == SegmentKind::traction_limited ? curve.traction_current() : c.phase_limit_a;
      set_piece(piece, tau, true, false, &motion, i, 0.0);
      set_constant_loss(piece.loss, current * current * r);
      return;
    }
    case Kind::exponential: {
      const double balance = curve.balancing_current();
      const double series = r + c.motors_on_pack * c.battery_resistance_ohm;
      const double j0 = c.torque_constant_nm_per_a / series * (p.omega_target - p.omega_start);
      const double decay = 1.0 / p.time_constant_s;
      set_piece(piece, tau, false, false, &motion, i, 0.0);
      piece.loss.terms = 3;
      piece.loss.coefficient = {r * balance * balance, 2.0 * r * balance * j0, r * j0 * j0};
      piece.loss.decay = {0.0, decay, 2.0 * decay};
      return;
    }
    case Kind::battery_arc:
      set_piece(piece, tau, false, true, &motion, i, 0.0);
      piece.loss = ExponentialLoss{};  // not read on the arc
      return;
    case Kind::hold:
      break;
  }
  const double current = curve.phase_current(p.omega_start);
  set_piece(piece, tau, true, false, &motion, i, 0.0);
  set_constant_loss(piece.loss, current * current * r);
}

}  // namespace

void set_constant_piece(LossPiece& p, double loss_w, double pack_current_a,
                        double duration_s) noexcept {
  set_piece(p, duration_s, true, false, nullptr, 0, pack_current_a);
  set_constant_loss(p.loss, loss_w);
}

void motion_pieces(const PhysicalMotion& motion, const PhysicalMotion::Instant& end,
                   LossPieces& out) noexcept {
  out.count = 0;
  for (std::size_t i = 0; i <= end.phase && i < motion.size(); ++i) {
    const PhysicalMotion::Phase& p = motion[i];
    const double tau = i == end.phase ? std::max(0.0, end.t_s - p.t_start_s) : p.duration_s;
    LossPiece& piece = out.piece[out.count++];
    set_phase_piece(motion, i, tau, piece);
    if (piece.on_arc) {
      piece.arc_u_end =
          i == end.phase ? end.arc_u : (p.duration_s == tau ? p.u_end : arc_point(piece, tau));
    }
  }
}

double loss_at(const LossPiece& p, double tau) noexcept {
  if (!p.on_arc) return p.loss.at(tau);
  const PhysicalConstants& c = p.motion->curve().constants();
  const double current = p.motion->arc()->current_at(arc_point(p, tau));
  return current * current * c.motor_resistance_ohm;
}

double pack_current_at(const LossPiece& p, double tau) noexcept {
  if (p.motion == nullptr) return p.pack_current_a;
  const PhysicalMotion::Phase& phase = (*p.motion)[p.phase];
  const PhysicalCurve& curve = p.motion->curve();
  if (p.on_arc)
    return curve.pack_draw_at_power(curve.constants().battery_limit_power_w).pack_current_a;
  return curve.pack_draw(p.motion->omega_in(phase, tau)).pack_current_a;
}

namespace {

// At or above this gap times tau a difference quotient of two exponentials is their difference
// over the gap. Each exponential, 1 + expm1, is within a few ulps of 1 (about 1e-16 absolute, not
// relative where it is far below 1), and the difference is at least 1 - 1/e of the larger, so the
// quotient is off by a few times 1e-16 / gap: a few ulps relative only where the larger exponential
// is near 1. Below it, expm1 of the gap keeps the difference from cancelling.
constexpr double kDirectDifference = 1.0;

// e^(lambda tau) and int_0^tau e^(lambda (tau - s)) ds = (e^(lambda tau) - 1) / lambda from
// e^(lambda tau) - 1.
double decay_of(double mode_less_one) noexcept { return 1.0 + mode_less_one; }
double constant_quotient(double mode_less_one, double rate) noexcept {
  return mode_less_one / rate;
}

// An exponential-sum loss's response over tau, from as few exponentials as the identities allow:
// each mode's e^(lambda_k tau) - 1 and each term's e^(-rho_j tau) - 1 (a term decaying twice as
// fast as another from that one's, e^(2x) - 1 = (e^x - 1)(e^x + 1)), which serve the decays, the
// convolutions int_0^tau e^(lambda_k (tau - s)) e^(-rho_j s) ds, the heat and the loss at tau.
void respond_to_exponentials(const ThermalNetwork& net, const ExponentialLoss& loss, double tau,
                             PieceResponse& r, Modes& convolution) noexcept {
  std::array<double, ExponentialLoss::kMaxTerms> less_one{}, term{};  // e^(-rho_j tau) (- 1)
  r.heat_j = r.end_loss_w = r.start_loss_w = 0.0;
  for (std::size_t j = 0; j < loss.terms; ++j) {
    const double rho = loss.decay[j];
    std::size_t half = 0;
    while (half < j && !(loss.decay[half] > 0.0 && loss.decay[half] * 2.0 == rho)) ++half;
    less_one[j] = rho == 0.0 ? 0.0
                  : half < j ? less_one[half] * (2.0 + less_one[half])
                             : std::expm1(-rho * tau);
    term[j] = 1.0 + less_one[j];
    r.heat_j += loss.coefficient[j] * (rho == 0.0 ? tau : -less_one[j] / rho);
    r.end_loss_w += loss.coefficient[j] * term[j];
    r.start_loss_w += loss.coefficient[j];
  }
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    const double rate = net.rate(k);
    const double mode_less_one = std::expm1(rate * tau);
    r.decay[k] = decay_of(mode_less_one);
    double sum = 0.0;
    for (std::size_t j = 0; j < loss.terms; ++j) {
      const double rho = loss.decay[j];
      const double gap = rate + rho;  // the quotient's (lambda_k - (-rho_j))
      double quotient = 0.0;
      if (rho == 0.0) {
        quotient = constant_quotient(mode_less_one, rate);
      } else if (std::fabs(gap) * tau >= kDirectDifference) {
        quotient = (r.decay[k] - term[j]) / gap;
      } else {
        quotient =
            exponential_difference_quotient(rate, -rho, tau, gap > 0.0 ? r.decay[k] : term[j]);
      }
      sum += loss.coefficient[j] * quotient;
    }
    convolution[k] = sum;
  }
}

}  // namespace

PieceResponse response(const ThermalNetwork& net, const LossPiece& p, double tau) noexcept {
  PieceResponse r;
  Modes convolution{};
  if (!p.on_arc) {
    respond_to_exponentials(net, p.loss, tau, r, convolution);
  } else {
    const PhysicalMotion::Phase& phase = (*p.motion)[p.phase];
    const double u = tau >= p.duration_s ? p.arc_u_end : arc_point(p, tau);
    if (u < phase.arc_start.u) {
      convolution = adaptive_quadrature(ArcLoss(*p.motion, phase), net, u, phase.arc_start.u, tau);
    }
    r.heat_j = p.motion->arc()->heat_from(phase.arc_start, u);
    const double current = p.motion->arc()->current_at(u);
    r.end_loss_w = current * current * p.motion->curve().constants().motor_resistance_ohm;
    r.start_loss_w = loss_at(p, 0.0);
    for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
      r.decay[k] = std::exp(net.rate(k) * tau);
    }
  }
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    r.forced[k] = net.gain(k) * convolution[k];
  }
  return r;
}

ConstantLossResponse::ConstantLossResponse(const ThermalNetwork& net, double tau_s) noexcept
    : tau(tau_s) {
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    const double mode_less_one = std::expm1(net.rate(k) * tau);
    decay[k] = decay_of(mode_less_one);
    quotient[k] = constant_quotient(mode_less_one, net.rate(k));
  }
}

// As respond_to_exponentials for one constant term: its sums start from 0, and e^(-0 tau) = 1.
PieceResponse ConstantLossResponse::at(const ThermalNetwork& net, double loss_w) const noexcept {
  PieceResponse r;
  r.decay = decay;
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    r.forced[k] = net.gain(k) * (0.0 + loss_w * quotient[k]);
  }
  r.heat_j = 0.0 + loss_w * tau;
  r.end_loss_w = 0.0 + loss_w * 1.0;
  r.start_loss_w = 0.0 + loss_w;
  return r;
}

void arc_nodes(const ThermalNetwork& net, const LossPiece& p, const ThermalNetwork::State& start,
               double tau_end, ArcNode* nodes, std::size_t count) noexcept {
  const PhysicalMotion::Phase& phase = (*p.motion)[p.phase];
  const BatteryArc& arc = *p.motion->arc();
  const ArcLoss loss(*p.motion, phase);
  const double r = p.motion->curve().constants().motor_resistance_ohm;
  const double u0 = phase.arc_start.u;
  const double u1 = arc_point(p, tau_end);
  for (std::size_t i = 0; i < count; ++i) {
    ArcNode& node = nodes[i];
    const double u = i + 1 == count
                         ? u1
                         : u0 + (u1 - u0) * static_cast<double>(i) / static_cast<double>(count - 1);
    node.tau = i == 0 ? 0.0 : i + 1 == count ? tau_end : arc.time_from(phase.arc_start, u);
    const double current = arc.current_at(u);
    node.loss_w = current * current * r;
    if (i == 0) {
      node.state = start;
      continue;
    }
    const ArcNode& before = nodes[i - 1];
    const double u_before =
        u0 + (u1 - u0) * static_cast<double>(i - 1) / static_cast<double>(count - 1);
    const Modes convolution =
        u < u_before ? adaptive_quadrature(loss, net, u, u_before, node.tau) : Modes{};
    for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
      node.state.mode[k] = std::exp(net.rate(k) * (node.tau - before.tau)) * before.state.mode[k] +
                           net.gain(k) * convolution[k];
    }
  }
}

PieceStep PieceResponse::from(const ThermalNetwork::State& start) const noexcept {
  PieceStep step;
  for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
    step.state.mode[k] = decay[k] * start.mode[k] + forced[k];
  }
  step.heat_j = heat_j;
  return step;
}

PieceStep advance(const ThermalNetwork& net, const LossPiece& p, const ThermalNetwork::State& start,
                  double tau) noexcept {
  return response(net, p, tau).from(start);
}

}  // namespace drivesweep::match_detail
