#pragma once
// Ties said out loud: what breaks a tie on the objective, and whether the best designs tie.

#include <string>

#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// What breaks a tie on the objective: "the smaller sprint_charge_mah (the study's \"then\")" or
// the default "the smaller wheel_speed_mismatch_percent", each "then grid order".
[[nodiscard]] std::string tie_break_rule(const Study& study);

// When designs tie with rank 1 on the objective (equal objective keys: about 12 significant
// digits), one sentence: how many (over every design of a grid run; among the ranked designs of
// a search) and what put rank 1 first, the secondary objective or, where #1 and #2 tie on it
// too, grid order. "" when no design ties rank 1.
[[nodiscard]] std::string tie_sentence(const Study& study, const SweepResult& result);

}  // namespace drivesweep
