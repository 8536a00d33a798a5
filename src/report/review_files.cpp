#include "drivesweep/report/review_files.hpp"

#include <system_error>

#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/report/plot_runner.hpp"
#include "drivesweep/report/results_files.hpp"

namespace drivesweep {
namespace {

// The PNGs a run may draw: removed before drawing, so that a plot this run does not draw (or
// a failed tool) never leaves an older run's PNG beside the new report.
void remove_old_plots(const std::filesystem::path& dir) {
  for (const char* f : {kSpeedPlotFile, kDistancePlotFile, kParetoPlotFile, kHeatMapPlotFile}) {
    std::error_code ec;
    std::filesystem::remove(dir / f, ec);
  }
}

PlotOutcome draw_plots(const Study& study, const SweepResult& result,
                       const std::filesystem::path& dir) {
  PlotOutcome outcome;
  outcome.requested = true;
  remove_old_plots(dir);
  if (result.interrupted) {
    outcome.problem = "the run was interrupted; plots are drawn for a complete run only";
    return outcome;
  }
  const PlotPlan plan = plan_plots(study, result, make_design_review(study, result));
  outcome.skipped = plan.skipped;
  if (plan.images.empty()) return outcome;
  outcome.data_file = kPlotDataFile;
  write_file_atomically(dir / kPlotDataFile, plan.data.dump() + "\n");
  const PlotRun run = run_plot_script(dir / kPlotDataFile, dir);
  outcome.script = run.script;
  if (!run.ok) {
    outcome.problem = run.problem;
    remove_old_plots(dir);  // never a partial set
    return outcome;
  }
  for (const PlotImage& image : plan.images) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(dir / image.file, ec)) {
      outcome.problem = "plot.py did not write " + image.file;
      remove_old_plots(dir);
      return outcome;
    }
  }
  outcome.images = plan.images;
  return outcome;
}

}  // namespace

std::string pareto_csv(const Study& study, const SweepResult& result) {
  SweepResult rows;
  const DesignReview review = make_design_review(study, result);
  if (review.pareto) {
    for (const ParetoGroup& g : review.pareto->groups) {
      rows.candidates.push_back(
          Candidate{rows.candidates.size() + 1, g.grid_index, g.design, g.metrics});
    }
  }
  return results_csv(study, rows);
}

PlotOutcome write_review_files(const Study& study, const SweepResult& result,
                               const std::filesystem::path& dir) {
  if (!study.report.pareto.empty()) {
    write_file_atomically(dir / kParetoCsvFile, pareto_csv(study, result));
  }
  if (!study.report.plots) return PlotOutcome{};
  return draw_plots(study, result, dir);
}

std::string describe_review_files(const Study& study, const PlotOutcome& plots) {
  std::string s;
  if (!study.report.pareto.empty()) s += std::string("Wrote ") + kParetoCsvFile + "\n";
  if (!plots.images.empty()) {
    s += "Plotted";
    for (const PlotImage& i : plots.images) s += " " + i.file;
    s += "\n";
  }
  return s;
}

std::string plot_warning(const PlotOutcome& plots) {
  if (plots.problem.empty()) return {};
  return "warning: plots not drawn: " + plots.problem +
         ". The tables were written (results.csv, results.json, report.md); the run does not "
         "fail for this.\n";
}

}  // namespace drivesweep
