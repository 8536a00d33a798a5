#pragma once
// The rules that relate a study's parameters to each other over all of its designs, checked
// once every parameter and constraint is read: what one parameter's values allow depends on
// another's (or on a belt's, or on a sensitivity range's), so no single section can check them.
// Each reports its problems to the study's Diagnostics, at the place the rule concerns.

#include "drivesweep/study/study.hpp"
#include "study/study_givens.hpp"

namespace drivesweep {

// Every same_as chain must end at a parameter with values that the study's model allows; the
// chain may not form a cycle; the linked parameter must meet its own rule with each value.
void check_same_as_links(const Study& study, const StudyGivens& givens);

// The normal loads need both p and q, and p + q > 0 in every design.
void check_centre_of_gravity(const Study& study, const StudyGivens& givens);

// Each belt's centre distance must clear the axle's smallest pulleys.
void check_belt_clearances(const Study& study, const StudyGivens& givens);

// The physical model needs the motor's resistance, and a battery current limit that leaves the
// pack a voltage in every design. Nothing for the spec model.
void check_physical_design(const Study& study, const StudyGivens& givens);

// Under the physical model, a sensitivity range of V_oc, n, R_b or B must leave the pack a
// voltage at its end too. Call it after the report section is read.
void check_sensitivity_battery_limit(const Study& study, const StudyGivens& givens);

}  // namespace drivesweep
