#pragma once
// The files the design-review output adds to a run's folder, staged in its OutputSet:
// pareto.csv (the columns of results.csv) when the study lists Pareto metrics, and when plots
// are asked for, plot-data.json and the PNGs scripts/plot.py draws from it. A missing plotting
// tool does not fail the run: the outcome says what happened, for report.md and the console.

#include <atomic>
#include <string>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/output_set.hpp"
#include "drivesweep/report/pareto_front.hpp"
#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/report/plot_outcome.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

inline constexpr const char* kParetoCsvFile = "pareto.csv";

// The Pareto front as results.csv writes candidates: rank (the row's place in the Pareto
// table), every parameter and every metric of each group's representative.
[[nodiscard]] std::string pareto_csv(const Study& study, const ParetoFront& front);

// Stages the files of `review` (the run's, from make_design_review) in `files`, the plots drawn
// into its staging folder; the PNGs a run may draw and this one does not are removed on commit,
// so that an older run's never sits beside the new report. Throws OutputError when a file
// cannot be written; never for the plotting tool. `stop` (may be null), set while the plots are
// drawn, stops the drawing: no PNG is kept.
[[nodiscard]] PlotOutcome write_review_files(const Study& study, const SweepResult& result,
                                             const DesignReview& review, OutputSet& files,
                                             const std::atomic<bool>* stop);

// Stages the plan's plot data in `files` and draws its PNGs into the staging folder with
// scripts/plot.py, keeping them only when every one was drawn; sets outcome's data_file, script
// and images, or its problem. Throws OutputError when the data cannot be written.
void draw_plan(const PlotPlan& plan, OutputSet& files, const std::atomic<bool>* stop,
               PlotOutcome& outcome);

// The console lines for the files written ("" when there were none).
[[nodiscard]] std::string describe_review_files(const DesignReview& review,
                                                const PlotOutcome& plots);
// One "warning: ..." line when plots were asked for and the tool failed or is missing, else ""
// (also when the drawing was interrupted: the run reports that itself).
[[nodiscard]] std::string plot_warning(const PlotOutcome& plots);

}  // namespace drivesweep
