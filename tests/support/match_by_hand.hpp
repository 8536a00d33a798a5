#pragma once
// The match model (docs/match-model.md) written out again for the tests, from the document and
// independently of src/model: each segment's motion (the physical model's, from PhysicalByHand),
// the two-node thermal network and the pack's charge integrated together by plain RK4 at a fixed
// small step; a step that crosses a kink of the curve, the distance, a maximum of the winding or
// its limit is cut there by bisection.

#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/match.hpp"

namespace drivesweep::test {

struct MatchByHand {
  bool reachable = false;
  double peak_winding_c = 0, end_winding_c = 0, end_case_c = 0;
  double charge_mah = 0, energy_j = 0;
  int sprints = 0;
  double first_sprint_time_s = 0, last_sprint_time_s = 0;  // NaN when none
  double winding_limit_time_s = 0;                         // NaN when never
  double winding_loss_j = 0, heat_to_ambient_j = 0;
  int cut_segments = 0;  // 1 when the match's end cut a segment
};

// The match's segments are only its input (MatchSegment, Match). A sprint or turn that cannot
// reach its end within total_time_s, even one the match cuts, makes it unreachable. h_moving_s
// steps a sprint or a turn, h_still_s a push or a rest.
[[nodiscard]] MatchByHand rk4_match(const Design& d, double total_time_s, const Match& m,
                                    double h_moving_s, double h_still_s);

// Pushing from T_a at a constant loss P: the time T_w - T_a takes to reach `rise`, by RK4 at step h
// and bisection inside the step that crosses it.
[[nodiscard]] double rk4_time_to_rise(const Design& d, double loss_w, double rise, double h_s);

}  // namespace drivesweep::test
