#include "drivesweep/report/review_files.hpp"

#include <filesystem>
#include <system_error>

#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/report/plot_runner.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/robust_report.hpp"

namespace drivesweep {

void draw_plan(const PlotPlan& plan, OutputSet& files, const std::atomic<bool>* stop,
               PlotOutcome& outcome) {
  outcome.data_file = kPlotDataFile;
  files.write(kPlotDataFile, plan.data.dump() + "\n");
  const std::filesystem::path& staging = files.staging_folder();
  const PlotRun run = run_plot_script(staging / kPlotDataFile, staging, stop);
  outcome.script = run.script;
  if (!run.ok) {
    outcome.problem = run.problem;
    outcome.interrupted = run.interrupted;
    return;
  }
  for (const PlotImage& image : plan.images) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(staging / image.file, ec)) {
      outcome.problem = "plot.py did not write " + image.file;
      return;  // never a partial set
    }
  }
  for (const PlotImage& image : plan.images) files.keep(image.file);
  outcome.images = plan.images;
}

namespace {

PlotOutcome draw_plots(const Study& study, const SweepResult& result, const DesignReview& review,
                       OutputSet& files, const std::atomic<bool>* stop) {
  PlotOutcome outcome;
  outcome.requested = true;
  if (result.interrupted) {
    outcome.problem = "the run was interrupted; plots are drawn for a complete run only";
    return outcome;
  }
  const PlotPlan plan = plan_plots(study, result, review);
  outcome.skipped = plan.skipped;
  if (plan.images.empty()) return outcome;
  draw_plan(plan, files, stop, outcome);
  return outcome;
}

}  // namespace

std::string pareto_csv(const Study& study, const ParetoFront& front) {
  // An uncertain study's rows: the nominal values, then the statistics the front is over.
  const bool robust = !front.nominal.empty();
  ResultsCsvWriter csv(study,
                       robust ? robust_pareto_csv_headers(study) : std::vector<std::string>{});
  for (std::size_t i = 0; i < front.groups.size(); ++i) {
    const ParetoGroup& g = front.groups[i];
    csv.add_row(i + 1, g.grid_index, g.design, robust ? front.nominal[i] : g.metrics,
                robust ? robust_pareto_csv_values(study, g.metrics) : std::vector<std::string>{});
  }
  return csv.text();
}

PlotOutcome write_review_files(const Study& study, const SweepResult& result,
                               const DesignReview& review, OutputSet& files,
                               const std::atomic<bool>* stop) {
  if (review.pareto) files.write(kParetoCsvFile, pareto_csv(study, *review.pareto));
  if (!study.report.plots) return PlotOutcome{};
  return draw_plots(study, result, review, files, stop);
}

std::string describe_review_files(const DesignReview& review, const PlotOutcome& plots) {
  std::string s;
  if (review.pareto) s += std::string("Wrote ") + kParetoCsvFile + "\n";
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
