#pragma once
// A match segment's winding loss, piece by piece, and the thermal network's exact response to
// each piece (docs/match-model.md): the loss is constant on a push, a rest and a flat phase of a
// motion, a sum of exponentials on a full-duty phase (i_p = I_n + j0 e^(-s/T)), and on a
// battery-limited arc the convolution is integrated by Gauss-Legendre quadrature in the arc's
// point u (t(u) is a closed form there): 8 points where a 4-point rule agrees with them to 1e-8
// (the 8-point rule's error then about 1e-16), else adaptively, to 1e-13 relative.

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/thermal_network.hpp"

namespace drivesweep::match_detail {

// One piece of a segment, over which the loss has one form.
struct LossPiece {
  double duration_s = 0;
  ExponentialLoss loss;  // unless on a battery arc
  bool constant = true;  // one constant term: w has at most one extremum on the piece
  bool on_arc = false;   // a battery-limited phase of `motion`
  double arc_u_end = 0;  // on_arc: the arc's point at duration_s
  const PhysicalMotion* motion = nullptr;  // a sprint's or a turn's; nullptr for push and rest
  std::size_t phase = 0;                   // the piece is motion[phase] from its start
  double pack_current_a = 0;               // push and rest (constant): M i_b
};

// Up to one piece per phase of a motion.
struct LossPieces {
  std::array<LossPiece, PhysicalCurve::kMaxSegments + 1> piece{};
  std::size_t count = 0;
};

// A push or a rest, written into p: a constant loss and pack current over duration_s.
void set_constant_piece(LossPiece& p, double loss_w, double pack_current_a,
                        double duration_s) noexcept;
// The pieces of a motion from rest to `end` (a finite instant of it).
void motion_pieces(const PhysicalMotion& motion, const PhysicalMotion::Instant& end,
                   LossPieces& out) noexcept;

[[nodiscard]] double loss_at(const LossPiece& p, double tau) noexcept;          // W
[[nodiscard]] double pack_current_at(const LossPiece& p, double tau) noexcept;  // M i_b, A

// The state tau (0 <= tau <= duration_s) into the piece from `start`, and the loss taken up.
struct PieceStep {
  ThermalNetwork::State state;
  double heat_j = 0;
};
[[nodiscard]] PieceStep advance(const ThermalNetwork& net, const LossPiece& p,
                                const ThermalNetwork::State& start, double tau) noexcept;

// Points of a battery-arc piece evenly spaced in its point u, from its start (node 0) to the
// point its first tau_end reaches (the last node): each node's time into the piece, state (each
// from the one before, by quadrature over the span between them) and loss.
struct ArcNode {
  double tau = 0;
  ThermalNetwork::State state;
  double loss_w = 0;
};
void arc_nodes(const ThermalNetwork& net, const LossPiece& p, const ThermalNetwork::State& start,
               double tau_end, ArcNode* nodes, std::size_t count) noexcept;

// What the piece's first tau does to any start: each mode decays by e^(lambda_k tau) and gains
// the forced beta_k I_k(tau); the loss taken up. It does not depend on the start, so a segment
// solved once (alpha = 0) keeps it.
struct PieceResponse {
  ThermalNetwork::Modes decay{}, forced{};
  double heat_j = 0;
  double start_loss_w = 0, end_loss_w = 0;  // the loss at the start and after tau
  [[nodiscard]] PieceStep from(const ThermalNetwork::State& start) const noexcept;
};
[[nodiscard]] PieceResponse response(const ThermalNetwork& net, const LossPiece& p,
                                     double tau) noexcept;

// The response to a constant loss over a fixed tau is linear in the loss: what does not depend on
// it (e^(lambda_k tau) and (e^(lambda_k tau) - 1) / lambda_k), computed once; at(loss) gives the
// same bits as response() of a constant piece of that loss and duration tau.
struct ConstantLossResponse {
  double tau = 0;
  ThermalNetwork::Modes decay{}, quotient{};
  ConstantLossResponse() = default;
  ConstantLossResponse(const ThermalNetwork& net, double tau_s) noexcept;
  [[nodiscard]] PieceResponse at(const ThermalNetwork& net, double loss_w) const noexcept;
};

// A piece left for later (not on a battery arc, so its loss is all it needs): from `start` to
// `end` over its first tau_end, its winding rise at most `bound`.
struct DeferredPiece {
  LossPiece piece;
  ThermalNetwork::State start, end;
  double tau_end = 0;
  double bound = 0;
};

class WindingPeak;

// Over the piece's first tau_end (whose response is `r` and end `end`): the highest winding rise
// (its ends and any maximum inside that could be above floor_rise, the highest yet), and the
// first tau where the winding rise reaches limit_rise (NaN when it does not, or when limit_rise
// is NaN). Where w is monotone over the piece (from bounds on its slope) the ends are all. With
// `later`, a piece off the arc that cannot reach the limit but may hold a maximum inside above
// its ends is not looked into: it is deferred to *later, and the answer is its ends; *later
// looks into it only if it could still hold the highest rise of all.
struct PieceScan {
  double peak_rise = 0;
  double limit_tau = 0;
};
[[nodiscard]] PieceScan scan(const ThermalNetwork& net, const LossPiece& p,
                             const ThermalNetwork::State& start, const PieceResponse& r,
                             const PieceStep& end, double tau_end, double floor_rise,
                             double limit_rise, WindingPeak* later = nullptr) noexcept;

// A match's highest winding rise as its pieces are scanned: the highest rise found, and the
// pieces scan defers, looked into when settled or as soon as kMaxDeferred are held, so that a
// match of any length holds a bounded list (the highest rise the same: a piece looked into early
// gives the same maxima, and one left out could not be above the highest).
class WindingPeak {
 public:
  static constexpr std::size_t kMaxDeferred = 64;
  WindingPeak() { deferred_.reserve(kMaxDeferred); }

  // The highest rise found yet (the deferred pieces' insides not looked into).
  [[nodiscard]] double found() const noexcept { return found_; }
  void found_rise(double rise) noexcept { found_ = std::max(found_, rise); }
  void defer(const ThermalNetwork& net, const DeferredPiece& d);
  // The highest rise of all: the deferred pieces looked into, highest bound first, while one
  // could hold a rise above the highest found (each stays at or below its bound); none left.
  [[nodiscard]] double settled(const ThermalNetwork& net);
  [[nodiscard]] std::size_t deferred_count() const noexcept { return deferred_.size(); }

 private:
  void settle(const ThermalNetwork& net);

  double found_ = 0.0;
  std::vector<DeferredPiece> deferred_;
};

}  // namespace drivesweep::match_detail
