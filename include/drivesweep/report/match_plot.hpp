#pragma once
// The match plot (docs/match-model.md): one motor's winding and case temperature against match
// time for the top three designs and the baseline, the windings' limit drawn; its data for
// scripts/plot.py.

#include <cstddef>

#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

inline constexpr const char* kMatchPlotFile = "match_temperature.png";
inline constexpr std::size_t kMatchPlotDesigns = 3;
// Samples of match time per line (each segment's ends besides).
inline constexpr std::size_t kMatchPlotSamples = 600;

// Adds the plot to `plan` for a study with a match, or says why it is left out (no feasible
// design); nothing for a study without a match.
void add_match_temperature_plot(const Study& study, const SweepResult& result, PlotPlan& plan);

}  // namespace drivesweep
