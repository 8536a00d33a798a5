#pragma once
// The data of a run's plots as the JSON that scripts/plot.py draws, and the PNGs it
// asks for. The meaning is decided here; the script only renders:
//   - speed and distance against time of the top designs (at most kMaxPlottedMotions lines;
//     designs with the same motion share one line), from the model's trajectory (for_each_row);
//   - the Pareto front on the first two Pareto metrics that vary over it, the ranked designs
//     for context, the rank-1 design and the knee point highlighted;
//   - a heat map of the best objective over the two swept parameters chosen by ObjectiveMaps;
//   - for an uncertain study, instead of the others, one box per top design (at most
//     kMaxBoxedDesigns) of its objective's spread across the scenarios (RobustSpread).
// No NaN or infinity is written: unknown values are null.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/plot_outcome.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

inline constexpr std::size_t kMaxPlottedMotions = 8;
inline constexpr std::size_t kMaxBoxedDesigns = 12;
inline constexpr const char* kPlotDataFile = "plot-data.json";
inline constexpr const char* kSpeedPlotFile = "speed_time.png";
inline constexpr const char* kDistancePlotFile = "distance_time.png";
inline constexpr const char* kParetoPlotFile = "pareto_front.png";
inline constexpr const char* kHeatMapPlotFile = "objective_heatmap.png";
inline constexpr const char* kRobustSpreadPlotFile = "robust_spread.png";

struct PlotPlan {
  nlohmann::ordered_json data;       // {"study": NAME, "plots": [{"kind", "file", ...}, ...]}
  std::vector<PlotImage> images;     // the PNGs the data asks for, in report order
  std::vector<std::string> skipped;  // plots left out and why
};

[[nodiscard]] PlotPlan plan_plots(const Study& study, const SweepResult& result,
                                  const DesignReview& review);

}  // namespace drivesweep
