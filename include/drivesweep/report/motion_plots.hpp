#pragma once
// The plots of speed and distance against time: one line per motion of the top designs (at most
// kMaxPlottedMotions; designs that move identically share a line), from the model's trajectory
// (for_each_row), with the study's baseline dashed beside them.

#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

// Adds both plots to `plan`, or why they are left out.
void add_motion_plots(const Study& study, const SweepResult& result, PlotPlan& plan);

}  // namespace drivesweep
