#include "drivesweep/report/review_files.hpp"

#include <filesystem>
#include <system_error>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/report/plot_runner.hpp"
#include "drivesweep/report/results_files.hpp"

namespace drivesweep {
namespace {

PlotOutcome draw_plots(const Study& study, const SweepResult& result, OutputSet& files,
                       const std::atomic<bool>* stop) {
  PlotOutcome outcome;
  outcome.requested = true;
  for (const char* f : {kSpeedPlotFile, kDistancePlotFile, kParetoPlotFile, kHeatMapPlotFile}) {
    files.remove_on_commit(f);  // unless drawn again (kept) below
  }
  if (result.interrupted) {
    outcome.problem = "the run was interrupted; plots are drawn for a complete run only";
    return outcome;
  }
  const PlotPlan plan = plan_plots(study, result, make_design_review(study, result));
  outcome.skipped = plan.skipped;
  if (plan.images.empty()) return outcome;
  outcome.data_file = kPlotDataFile;
  files.write(kPlotDataFile, plan.data.dump() + "\n");
  const std::filesystem::path& staging = files.staging_folder();
  const PlotRun run = run_plot_script(staging / kPlotDataFile, staging, stop);
  outcome.script = run.script;
  if (!run.ok) {
    outcome.problem = run.problem;
    outcome.interrupted = run.interrupted;
    return outcome;
  }
  for (const PlotImage& image : plan.images) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(staging / image.file, ec)) {
      outcome.problem = "plot.py did not write " + image.file;
      return outcome;  // never a partial set
    }
  }
  for (const PlotImage& image : plan.images) files.keep(image.file);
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

PlotOutcome write_review_files(const Study& study, const SweepResult& result, OutputSet& files,
                               const std::atomic<bool>* stop) {
  if (!study.report.pareto.empty()) files.write(kParetoCsvFile, pareto_csv(study, result));
  if (!study.report.plots) return PlotOutcome{};
  return draw_plots(study, result, files, stop);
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
  if (plots.problem.empty() || plots.interrupted) return {};  // the run says it was interrupted
  return "warning: plots not drawn: " + plots.problem +
         ". The tables were written (results.csv, results.json, report.md); the run does not "
         "fail for this.\n";
}

}  // namespace drivesweep
