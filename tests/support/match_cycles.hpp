#pragma once
// The match tests' duty cycle: a 16 ft sprint, a 3 s push, a half turn and a 2 s rest, repeated
// for duration_s (the match block's example cycle).

#include "drivesweep/model/match.hpp"
#include "support/by_hand.hpp"

namespace drivesweep::test {

inline Match sprint_push_turn_rest(double duration_s) {
  using Kind = MatchSegment::Kind;
  using spec_units::kFt;
  using spec_units::kPi;
  Match m;
  m.duration_s = duration_s;
  m.cycle = {{Kind::sprint, 16 * kFt}, {Kind::push, 3.0}, {Kind::turn, kPi}, {Kind::rest, 2.0}};
  return m;
}

}  // namespace drivesweep::test
