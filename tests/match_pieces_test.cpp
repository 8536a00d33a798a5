// A match segment's pieces: the network's response to an exponential-sum loss against RK4 on
// the document's ODE (on both sides of the point where a difference quotient stops taking expm1,
// a decay twice another, and a decay at a mode's rate); a push's response computed once per
// duration against the plain one; and a match whose hottest moments are inside its pieces,
// against its own trace at a fine step (the pieces the scan leaves for later); and a long match
// whose every sprint defers a piece, holding no more than a bounded number at once, and a piece
// deferred with a NaN bound, which hides none of the others.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "drivesweep/model/drive_constants.hpp"
#include "drivesweep/model/match.hpp"
#include "drivesweep/model/physical_curve.hpp"
#include "drivesweep/model/physical_motion.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "drivesweep/model/thermal_network.hpp"
#include "model/match_pieces.hpp"
#include "support/match_cycles.hpp"
#include "support/near.hpp"

namespace drivesweep {
namespace {

using match_detail::LossPiece;
using match_detail::PieceResponse;
using match_detail::PieceScan;
using match_detail::PieceStep;
using match_detail::WindingPeak;
using Kind = MatchSegment::Kind;
using test::near_rel;

constexpr double kRwc = 0.6, kRca = 3.0, kCw = 25.0, kCc = 400.0;

LossPiece exponential_piece(const ExponentialLoss& loss, double tau) {
  LossPiece p;
  p.duration_s = tau;
  p.loss = loss;
  p.constant = loss.terms == 1;
  return p;
}

TEST(MatchPieces, AResponseSolvesTheNetworksOdeExactly) {
  const ThermalNetwork net(kRwc, kRca, kCw, kCc);
  const double fast = -net.rate(1);
  const double tau = 0.8;
  // Decays mu and 2 mu (a full-duty phase's shape) with (mu - fast) tau below, at and above 1,
  // and mu at the fast mode's rate itself.
  for (const double mu : {fast + 0.5 / tau, fast + 1.0 / tau, fast + 3.0 / tau, fast}) {
    ExponentialLoss loss;
    loss.terms = 3;
    loss.coefficient = {40.0, 300.0, 120.0};
    loss.decay = {0.0, mu, 2.0 * mu};
    const double w0 = 12.0, c0 = 5.0;
    const PieceResponse r = match_detail::response(net, exponential_piece(loss, tau), tau);
    const match_detail::PieceStep step = r.from(net.from_rises(w0, c0));
    const test::NetworkByRk4 want =
        test::network_by_rk4(kRwc, kRca, kCw, kCc, loss, w0, c0, tau, 40000);
    EXPECT_TRUE(near_rel(net.winding_rise(step.state), want.winding_rise, 1e-12)) << mu;
    EXPECT_TRUE(near_rel(net.case_rise(step.state), want.case_rise, 1e-12)) << mu;
    EXPECT_TRUE(near_rel(step.heat_j, want.heat_j, 1e-12)) << mu;
    EXPECT_TRUE(near_rel(r.start_loss_w, loss.at(0.0), 1e-15)) << mu;
    EXPECT_TRUE(near_rel(r.end_loss_w, loss.at(tau), 1e-14)) << mu;
    for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
      EXPECT_TRUE(near_rel(r.decay[k], std::exp(net.rate(k) * tau), 1e-15)) << mu;
    }
  }
}

TEST(MatchPieces, APushsResponseOnceForItsDurationIsThePlainResponse) {
  const ThermalNetwork net(kRwc, kRca, kCw, kCc);
  const double tau = 3.0;
  const match_detail::ConstantLossResponse once(net, tau);
  for (const double loss_w : {0.0, 1.0, 37.5, 812.25}) {
    const PieceResponse got = once.at(net, loss_w);
    const PieceResponse want =
        match_detail::response(net, exponential_piece(ExponentialLoss::constant(loss_w), tau), tau);
    for (std::size_t k = 0; k < ThermalNetwork::kModes; ++k) {
      EXPECT_EQ(got.decay[k], want.decay[k]);
      EXPECT_EQ(got.forced[k], want.forced[k]);
    }
    EXPECT_EQ(got.heat_j, want.heat_j);
    EXPECT_EQ(got.start_loss_w, want.start_loss_w);
    EXPECT_EQ(got.end_loss_w, want.end_loss_w);
  }
}

// A light winding tied closely to its case peaks inside each sprint (on its full-duty phase, or
// its battery-limited arc) and cools after; over several sprints and rests, with copper's
// coefficient, the highest winding temperature is the highest of the trace at a fine step (to
// the curvature's share of a step) and never below it.
TEST(MatchPieces, TheHottestMomentInsideAPieceIsFoundOverAWholeMatch) {
  for (const double battery_limit : {0.0, 25.0}) {
    const Design d = test::light_winding_tied_to_case(battery_limit);
    Match m;
    m.duration_s = 30.0;
    m.cycle = {{Kind::sprint, 14.0}, {Kind::rest, 3.0}, {Kind::sprint, 6.0}, {Kind::rest, 1.0}};
    SimulationSettings s;
    s.model = DriveModel::physical;
    s.total_time_s = 5.0;
    s.time_step_s = 2e-4;
    std::vector<MatchSample> trace;
    const MatchOutcome o = run_match(d, s, m, &trace);
    ASSERT_TRUE(o.reachable);
    // The hottest sample, and the hottest at a segment's start or end (its first and last).
    double hottest = -1e300, hottest_end = -1e300;
    for (std::size_t i = 0; i < trace.size(); ++i) {
      hottest = std::max(hottest, trace[i].winding_c);
      const bool first = i == 0 || trace[i - 1].segment != trace[i].segment;
      const bool last = i + 1 == trace.size() || trace[i + 1].segment != trace[i].segment;
      if (first || last) hottest_end = std::max(hottest_end, trace[i].winding_c);
    }
    const double rise = o.peak_winding_c - d.ambient_temperature_c;
    EXPECT_GE(o.peak_winding_c, hottest - 1e-12 * rise);
    EXPECT_LE(o.peak_winding_c, hottest + 1e-6 * rise);
    EXPECT_GT(o.peak_winding_c, hottest_end + 0.01);                 // inside a segment indeed
    EXPECT_EQ(o.peak_winding_c, run_match(d, s, m).peak_winding_c);  // the trace changes nothing
  }
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A light winding tied closely to its case at alpha = 0 (one resistance) and its 14 m sprint, in
// pieces, the winding hottest inside them.
struct LightSprint {
  Design design = at_one_resistance(test::light_winding_tied_to_case(0.0));
  ThermalNetwork net{design.motor_winding_to_case_k_per_w, design.motor_case_to_ambient_k_per_w,
                     design.motor_heat_capacity_j_per_k, design.motor_case_heat_capacity_j_per_k};
  PhysicalCurve curve{physical_constants(design, derive_constants(design), Axle::front)};
  PhysicalMotion motion{curve};
  PhysicalMotion::Instant end = motion.instant_at_distance(14.0);
  match_detail::LossPieces pieces;
  LightSprint() { match_detail::motion_pieces(motion, end, pieces); }
  static Design at_one_resistance(Design d) {
    d.motor_resistance_temperature_coefficient_per_k = 0.0;
    return d;
  }
};

// A sprint and a rest over thousands of cycles, the winding hottest inside each sprint, scanned
// piece by piece as the match does at alpha = 0 (one resistance: each segment solved once). Every
// sprint defers a piece, but no more than WindingPeak::kMaxDeferred are held at once, and the
// highest rise is the same bits as scanning each piece at once, and as the match's.
TEST(MatchPieces, ALongMatchHoldsABoundedNumberOfDeferredPiecesAndTheSamePeak) {
  constexpr int kCycles = 3000;
  const LightSprint sprint;
  const Design& d = sprint.design;
  const ThermalNetwork& net = sprint.net;
  const PhysicalMotion::Instant& end = sprint.end;
  match_detail::LossPieces cycle = sprint.pieces;
  match_detail::set_constant_piece(cycle.piece[cycle.count++], 0.0, 0.0, 3.0);

  WindingPeak deferring;
  double at_once = 0.0;
  std::size_t deferred = 0, most_held = 0;
  ThermalNetwork::State x{};
  for (int c = 0; c < kCycles; ++c) {
    for (std::size_t i = 0; i < cycle.count; ++i) {
      const LossPiece& p = cycle.piece[i];
      const PieceResponse r = match_detail::response(net, p, p.duration_s);
      const PieceStep step = r.from(x);
      const std::size_t held = deferring.deferred_count();
      const PieceScan later =
          scan(net, p, x, r, step, p.duration_s, deferring.found(), kNaN, &deferring);
      deferring.found_rise(later.peak_rise);
      if (deferring.deferred_count() != held) ++deferred;
      most_held = std::max(most_held, deferring.deferred_count());
      at_once = std::max(at_once, scan(net, p, x, r, step, p.duration_s, at_once, kNaN).peak_rise);
      x = step.state;
    }
  }
  EXPECT_GE(deferred, static_cast<std::size_t>(kCycles));
  EXPECT_LE(most_held, WindingPeak::kMaxDeferred);
  const double peak = deferring.settled(net);
  EXPECT_EQ(peak, at_once);
  EXPECT_EQ(deferring.deferred_count(), 0u);

  // The match itself, its last rest cut halfway (the winding cools on a rest).
  Match m;
  m.cycle = {{Kind::sprint, 14.0}, {Kind::rest, 3.0}};
  m.duration_s = kCycles * (end.t_s + 3.0) - 1.5;
  SimulationSettings s;
  s.model = DriveModel::physical;
  s.total_time_s = 5.0;
  const MatchOutcome o = run_match(d, s, m);
  ASSERT_TRUE(o.reachable);
  EXPECT_EQ(o.sprints, kCycles);
  EXPECT_EQ(o.peak_winding_c, d.ambient_temperature_c + at_once);
}

// A piece deferred with a NaN bound (as from a NaN state) hides none of the others: the highest
// rise is still the one inside the sprint, as scanning its pieces at once finds it.
TEST(MatchPieces, ADeferredPieceOfNaNBoundHidesNoneOfTheOthers) {
  const LightSprint sprint;
  const ThermalNetwork& net = sprint.net;
  match_detail::DeferredPiece unknown;
  match_detail::set_constant_piece(unknown.piece, 10.0, 0.0, 1.0);
  unknown.start.mode = unknown.end.mode = {kNaN, kNaN};
  unknown.tau_end = 1.0;
  unknown.bound = kNaN;
  WindingPeak deferring;
  deferring.defer(net, unknown);
  double at_once = 0.0, highest_end = 0.0;
  ThermalNetwork::State x{};
  for (std::size_t i = 0; i < sprint.pieces.count; ++i) {
    const LossPiece& p = sprint.pieces.piece[i];
    const PieceResponse r = match_detail::response(net, p, p.duration_s);
    const PieceStep step = r.from(x);
    deferring.found_rise(
        scan(net, p, x, r, step, p.duration_s, deferring.found(), kNaN, &deferring).peak_rise);
    at_once = std::max(at_once, scan(net, p, x, r, step, p.duration_s, at_once, kNaN).peak_rise);
    highest_end = std::max(highest_end, net.winding_rise(step.state));
    x = step.state;
  }
  ASSERT_GE(deferring.deferred_count(), 2u);  // the sprint deferred a piece too
  EXPECT_GT(at_once, highest_end + 0.01);     // inside a piece indeed
  EXPECT_EQ(deferring.settled(net), at_once);
}

}  // namespace
}  // namespace drivesweep
