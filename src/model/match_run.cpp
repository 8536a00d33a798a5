// run_match: the segments of a match one after another, each at the resistance frozen at its
// start, the thermal network carried across them exactly (docs/match-model.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "drivesweep/model/match.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/pivot_turn.hpp"
#include "drivesweep/model/sprint_integrals.hpp"
#include "match_pieces.hpp"

namespace drivesweep {
namespace {

using namespace match_detail;
using Kind = MatchSegment::Kind;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kCoulombsPerMilliampHour = 3.6;
constexpr double kResistanceReferenceC = 25.0;
// Bounds a match's work for any accepted input (segments of a microsecond over an hour).
constexpr std::size_t kMaxSegments = 10'000'000;

MatchOutcome unreachable() noexcept {
  MatchOutcome o;
  o.reachable = false;
  o.peak_winding_c = o.end_winding_c = o.end_case_c = o.charge_mah = o.energy_j = kNaN;
  o.battery_used_fraction = o.first_sprint_time_s = o.last_sprint_time_s = kNaN;
  o.winding_limit_time_s = o.winding_loss_j = o.heat_to_ambient_j = kNaN;
  return o;
}

// A segment's pieces, what each does over its whole length, the segment's duration and charge
// (coulombs) when completed, and for a sprint or a turn its motion.
struct SegmentSolution {
  LossPieces pieces;
  std::array<PieceResponse, PhysicalCurve::kMaxSegments + 1> responses{};
  double duration_s = 0;
  double charge_c = 0;

  void respond(const ThermalNetwork& net) noexcept {
    for (std::size_t i = 0; i < pieces.count; ++i) {
      responses[i] = response(net, pieces.piece[i], pieces.piece[i].duration_s);
    }
  }
};

// A sprint or a turn solved at one frozen resistance: the curve, the motion from rest (which
// refers to the curve, so the two stay where they were built) and the instant it covers its
// distance; when reachable, it writes the segment's solution into `solution` (kept apart, and
// reused, so that solving anew writes only the pieces it has).
struct SolvedMotion {
  double resistance_ohm;
  PhysicalCurve curve;
  PhysicalMotion motion;
  PhysicalMotion::Instant end;
  bool reachable;

  SolvedMotion(double r, const PhysicalConstants& c, double distance_m, double total_time_s,
               const ThermalNetwork& net, SegmentSolution& solution)
      : resistance_ohm(r),
        curve(c),
        motion(curve),
        end(motion.instant_at_distance(distance_m)),
        reachable(curve.moves() && end.t_s <= total_time_s) {
    if (!reachable) return;
    motion_pieces(motion, end, solution.pieces);
    solution.respond(net);
    solution.duration_s = end.t_s;
    solution.charge_c = sprint_charge_c(motion, end);
  }
  SolvedMotion(const SolvedMotion&) = delete;
  SolvedMotion& operator=(const SolvedMotion&) = delete;
};

// A push or a rest, solved at resistance_ohm (a rest's does not depend on it); its solution is
// the slot's.
struct SolvedStill {
  double resistance_ohm = kNaN;
  std::optional<ConstantLossResponse> unit;  // a push's, over its duration
};

class MatchRun {
 public:
  MatchRun(const Design& d, const SimulationSettings& s, const Match& m,
           std::vector<MatchSample>* trace)
      : d_(d),
        s_(s),
        m_(m),
        trace_(trace),
        dc_(derive_constants(d)),
        straight_(physical_constants(d, dc_, Axle::front)),
        net_(d.motor_winding_to_case_k_per_w, d.motor_case_to_ambient_k_per_w,
             d.motor_heat_capacity_j_per_k, d.motor_case_heat_capacity_j_per_k),
        motions_(m.cycle.size()),
        stills_(m.cycle.size()),
        solutions_(m.cycle.size()) {
    if (d.has_winding_limit()) limit_rise_ = d.motor_max_winding_temperature_c - ambient();
    if (d.has_footprint()) pivot_ = pivot_geometry(d);
  }

  MatchOutcome run() {
    std::size_t number = 0;
    while (t_ < m_.duration_s) {
      if (number == kMaxSegments) return unreachable();
      const std::size_t slot = number % m_.cycle.size();
      if (!run_segment(slot, number)) return unreachable();
      ++number;
    }
    return outcome(peak_.settled(net_));
  }

 private:
  [[nodiscard]] double ambient() const noexcept { return d_.ambient_temperature_c; }

  // R(T_w) = R_m (1 + alpha (T_w - 25 C)) now.
  [[nodiscard]] double frozen_resistance() const noexcept {
    const double winding_c = ambient() + net_.winding_rise(x_);
    return d_.motor_resistance_ohm * (1.0 + d_.motor_resistance_temperature_coefficient_per_k *
                                                (winding_c - kResistanceReferenceC));
  }

  // physical_constants at winding resistance r (the only constant that depends on it).
  [[nodiscard]] PhysicalConstants straight_constants(double r) const noexcept {
    PhysicalConstants c = straight_;
    c.motor_resistance_ohm = r;
    return c;
  }

  // The slot's sprint or turn at resistance r, solved again only when r has changed.
  const SolvedMotion& solved_motion(std::size_t slot, double r) {
    std::optional<SolvedMotion>& cached = motions_[slot];
    if (cached && cached->resistance_ohm == r) return *cached;
    const MatchSegment& seg = m_.cycle[slot];
    const PhysicalConstants straight = straight_constants(r);
    if (seg.kind == Kind::sprint) {
      cached.emplace(r, straight, seg.amount, s_.total_time_s, net_, solutions_[slot]);
    } else {
      cached.emplace(r, pivot_constants(d_, dc_, straight, pivot_),
                     seg.amount / pivot_.turn_rate_per_surface_m, s_.total_time_s, net_,
                     solutions_[slot]);
    }
    return *cached;
  }

  // The slot's push or rest: a constant loss and pack current (a push's at resistance r: the
  // physical model's at omega = 0), solved again only when r has changed.
  const SegmentSolution& solved_still(std::size_t slot, double r) {
    SolvedStill& cached = stills_[slot];
    SegmentSolution& solution = solutions_[slot];
    const MatchSegment& seg = m_.cycle[slot];
    const bool push = seg.kind == Kind::push;
    if (solution.pieces.count == 1 && (!push || cached.resistance_ohm == r)) return solution;
    double loss = 0.0, pack = 0.0;
    if (push) {
      const PhysicalCurve curve(straight_constants(r), PhysicalCurve::kWithoutSegments);
      const double current = curve.phase_current(0.0);
      loss = current * current * r;
      pack = curve.pack_draw(0.0).pack_current_a;
    }
    cached.resistance_ohm = r;
    solution.pieces.count = 1;
    set_constant_piece(solution.pieces.piece[0], loss, pack, seg.amount);
    if (push) {
      if (!cached.unit) cached.unit.emplace(net_, seg.amount);
      solution.responses[0] = cached.unit->at(net_, loss);
    } else {
      solution.respond(net_);
    }
    solution.duration_s = seg.amount;
    solution.charge_c = pack * seg.amount;
    return solution;
  }

  // The segment's solution and, for a motion, the motion; nullopt when it is unreachable.
  struct Plan {
    const SegmentSolution* solution = nullptr;
    const SolvedMotion* motion = nullptr;
  };

  std::optional<Plan> plan(std::size_t slot, double r) {
    const MatchSegment& seg = m_.cycle[slot];
    if (seg.kind == Kind::rest || seg.kind == Kind::push) {
      return Plan{&solved_still(slot, r), nullptr};
    }
    const SolvedMotion& solved = solved_motion(slot, r);
    if (!solved.reachable) return std::nullopt;
    return Plan{&solutions_[slot], &solved};
  }

  // The pack's charge over the segment's first tau (coulombs).
  [[nodiscard]] static double segment_charge(const Plan& p, double tau, bool completed) noexcept {
    if (completed) return p.solution->charge_c;
    if (p.motion == nullptr) return p.solution->pieces.piece[0].pack_current_a * tau;
    const PhysicalMotion& motion = p.motion->motion;
    return sprint_charge_c(motion, motion.instant_at_time(tau));
  }

  bool run_segment(std::size_t slot, std::size_t number) {
    const std::optional<Plan> p = plan(slot, frozen_resistance());
    if (!p) return false;
    const SegmentSolution& sol = *p->solution;
    const double t0 = t_;
    const double cut = std::min(sol.duration_s, m_.duration_s - t0);
    const bool completed = sol.duration_s <= m_.duration_s - t0;
    const double charge_before = charge_c_;
    if (trace_ != nullptr) record(number, slot, *p, 0, 0.0, x_, charge_before);
    for (std::size_t i = 0; i < sol.pieces.count; ++i) {
      const LossPiece& piece = sol.pieces.piece[i];
      const double offset = piece_start(piece);
      if (i > 0 && !(offset < cut)) break;
      const double tau = std::max(0.0, std::min(piece.duration_s, cut - offset));
      const PieceResponse cut_response =
          tau == piece.duration_s ? PieceResponse{} : response(net_, piece, tau);
      const PieceResponse& r = tau == piece.duration_s ? sol.responses[i] : cut_response;
      const PieceStep step = r.from(x_);
      if (trace_ != nullptr) trace_inside(number, slot, *p, i, offset, tau, charge_before);
      const PieceScan found =
          scan(net_, piece, x_, r, step, tau, peak_.found(), limit_rise_, &peak_);
      peak_.found_rise(found.peak_rise);
      if (found.limit_tau == found.limit_tau) {
        limit_time_s_ = t0 + offset + found.limit_tau;
        limit_rise_ = kNaN;  // found: looked for no more
      }
      loss_j_ += step.heat_j;
      case_rise_integral_ += net_.case_rise_integral(x_, step.state, step.heat_j);
      x_ = step.state;
    }
    charge_c_ += segment_charge(*p, cut, completed);
    t_ = t0 + cut;
    if (trace_ != nullptr) record(number, slot, *p, last_piece(*p, cut), cut, x_, charge_c_);
    if (m_.cycle[slot].kind == Kind::sprint && completed) {
      if (sprints_ == 0) first_sprint_s_ = sol.duration_s;
      last_sprint_s_ = sol.duration_s;
      ++sprints_;
    }
    return true;
  }

  // Where a piece starts in its segment.
  [[nodiscard]] static double piece_start(const LossPiece& piece) noexcept {
    return piece.motion != nullptr ? (*piece.motion)[piece.phase].t_start_s : 0.0;
  }

  // The piece running at segment time tau.
  [[nodiscard]] static std::size_t last_piece(const Plan& p, double tau) noexcept {
    const LossPieces& pieces = p.solution->pieces;
    std::size_t i = 0;
    while (i + 1 < pieces.count && piece_start(pieces.piece[i + 1]) < tau) ++i;
    return i;
  }

  void record(std::size_t number, std::size_t slot, const Plan& p, std::size_t piece, double tau,
              const ThermalNetwork::State& x, double charge_c) {
    const LossPiece& lp = p.solution->pieces.piece[piece];
    MatchSample sample;
    sample.segment = number;
    sample.kind = m_.cycle[slot].kind;
    sample.t_s = t_;
    sample.winding_c = ambient() + net_.winding_rise(x);
    sample.case_c = ambient() + net_.case_rise(x);
    sample.pack_current_a = pack_current_at(lp, tau - piece_start(lp));
    sample.charge_mah = charge_c / kCoulombsPerMilliampHour;
    trace_->push_back(sample);
  }

  // Samples at the multiples of the time step inside piece i (segment times offset to
  // offset + tau, the segment starting at match time t_).
  void trace_inside(std::size_t number, std::size_t slot, const Plan& p, std::size_t i,
                    double offset, double tau, double charge_before) {
    const double dt = s_.time_step_s;
    const LossPiece& piece = p.solution->pieces.piece[i];
    const double from = t_ + offset;
    const double to = from + tau;
    for (double k = std::floor(from / dt) + 1.0; k * dt < to; k += 1.0) {
      const double inside = k * dt - from;
      if (!(inside > 0.0)) continue;
      const PieceStep step = advance(net_, piece, x_, inside);
      MatchSample sample;
      sample.segment = number;
      sample.kind = m_.cycle[slot].kind;
      sample.t_s = k * dt;
      sample.winding_c = ambient() + net_.winding_rise(step.state);
      sample.case_c = ambient() + net_.case_rise(step.state);
      sample.pack_current_a = pack_current_at(piece, inside);
      sample.charge_mah =
          (charge_before + segment_charge(p, offset + inside, false)) / kCoulombsPerMilliampHour;
      trace_->push_back(sample);
    }
  }

  // The outcome, the match's highest winding rise being peak_rise.
  [[nodiscard]] MatchOutcome outcome(double peak_rise) const noexcept {
    MatchOutcome o;
    o.reachable = true;
    o.peak_winding_c = ambient() + peak_rise;
    o.end_winding_c = ambient() + net_.winding_rise(x_);
    o.end_case_c = ambient() + net_.case_rise(x_);
    o.charge_mah = charge_c_ / kCoulombsPerMilliampHour;
    o.energy_j = d_.battery_voltage_v * charge_c_;
    o.battery_used_fraction =
        d_.has_battery_capacity() ? o.charge_mah / d_.battery_capacity_mah : kNaN;
    o.sprints = sprints_;
    o.first_sprint_time_s = first_sprint_s_;
    o.last_sprint_time_s = last_sprint_s_;
    o.winding_limit_time_s = limit_time_s_;
    o.winding_loss_j = loss_j_;
    o.heat_to_ambient_j = case_rise_integral_ / d_.motor_case_to_ambient_k_per_w;
    return o;
  }

  const Design& d_;
  const SimulationSettings& s_;
  const Match& m_;
  std::vector<MatchSample>* trace_;
  DriveConstants dc_;
  PhysicalConstants straight_;  // at R_m
  ThermalNetwork net_;
  PivotGeometry pivot_;
  std::vector<std::optional<SolvedMotion>> motions_;
  std::vector<SolvedStill> stills_;
  std::vector<SegmentSolution> solutions_;  // each slot's, of its motion or its push or rest
  WindingPeak peak_;                        // the highest winding rise
  ThermalNetwork::State x_{};               // T_w = T_c = T_a at the start
  double t_ = 0;
  double charge_c_ = 0;
  double loss_j_ = 0;
  double case_rise_integral_ = 0;
  double limit_rise_ = kNaN;
  double limit_time_s_ = kNaN;
  int sprints_ = 0;
  double first_sprint_s_ = kNaN;
  double last_sprint_s_ = kNaN;
};

}  // namespace

MatchOutcome run_match(const Design& d, const SimulationSettings& settings, const Match& m,
                       std::vector<MatchSample>* trace) {
  if (!d.has_thermal_network() || m.cycle.empty() || !(m.duration_s > 0.0)) return unreachable();
  for (const MatchSegment& seg : m.cycle) {
    if (seg.kind == Kind::turn && !d.has_footprint()) return unreachable();
  }
  return MatchRun(d, settings, m, trace).run();
}

}  // namespace drivesweep
