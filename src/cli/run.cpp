// `drivesweep run STUDY.json`: the sweep, ranked, written to results.csv/json and report.md.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress_bar.hpp"
#include "cli/run_search.hpp"
#include "cli/run_summary.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/html_report.hpp"
#include "drivesweep/report/output_set.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/report/review_files.hpp"
#include "drivesweep/report/review_observer.hpp"
#include "drivesweep/search/run_readiness.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/grid.hpp"
#include "drivesweep/sweep/study_evaluation.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep::cli {
namespace {

struct RunOptions {
  std::string study;
  unsigned jobs = 0;  // 0: every core
  std::optional<std::string> out;
  std::optional<std::size_t> top;
  bool quiet = false;
  bool no_prune = false;  // --no-prune: the plain enumeration, for checking the pruned one
  bool plots = false;     // --plots: as "report": {"plots": true}
  bool html = false;      // --html: as "report": {"html": true}
  double max_designs = kDefaultMaxDesigns;
};

int run_run(const RunOptions& o) {
  Study study = load_study_file(o.study);
  // The run's judges, built once: the readiness check and the run judge with them (they read
  // the study as it is then, --top and the report flags set below included).
  const StudyEvaluation evaluation(study);
  check_ready_to_run(evaluation, study.search, o.max_designs);
  print_warnings(study.warnings);
  if (o.top) study.top = *o.top;
  const std::filesystem::path dir =
      o.out ? std::filesystem::path(*o.out) : std::filesystem::path(study.output_folder);
  prepare_output_folder(dir, {"results.csv", "results.json", "report.md"});
  if (study.search == SearchMethod::nlopt) {
    return run_nlopt_search(evaluation, dir, o.max_designs, o.plots, o.html,
                            !o.quiet && ::isatty(STDERR_FILENO));
  }
  if (o.plots) study.report.plots = true;
  if (o.html) study.report.html = true;

  SweepOptions options;
  options.jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  options.top = study.top;
  options.prune = !o.no_prune;
  options.max_designs = o.max_designs;
  options.stop = &install_interrupt_flag();
  // An uncertain study's time goes into its (design, scenario) pairs: those are counted.
  const bool robust = study.uncertainty.has_value();
  ProgressBar bar(robust ? 0 : static_cast<std::uint64_t>(raw_grid_size(study)),
                  !o.quiet && ::isatty(STDERR_FILENO),
                  robust ? "(design, scenario) pairs" : "designs");
  options.progress = [&bar, robust](const SweepProgress& p) {
    if (!robust) return bar.update(p.designs);
    bar.set_total(p.pairs_estimated);
    bar.update(p.pairs);
  };
  options.make_observer = review_observer_factory(study);  // Pareto archive, heat-map data
  const SweepResult result = run_sweep(evaluation, options);
  bar.finish();
  const DesignReview review = make_design_review(study, result);

  OutputSet files(dir);  // replaced together, once every one is written
  files.write("results.csv", results_csv(study, result));
  files.write("results.json", results_json(study, result, review));
  const PlotOutcome plots = write_review_files(study, result, review, files, options.stop);
  files.write("report.md", report_markdown(study, result, review, plots));
  const HtmlOutcome html = write_html_report(study, result, review, files);
  files.commit();

  print_run_summary(study, result, "", dir);
  std::cout << describe_review_files(review, plots) << std::flush;
  std::cout << describe_html_report(html) << std::flush;
  std::cerr << plot_warning(plots) << html_warning(html);
  if (result.interrupted) {
    std::cerr << "interrupted: " << result.counts.evaluated() << " of " << result.counts.total
              << " designs evaluated; the results cover those";
    if (result.spreads_cut_at) {
      std::cerr << " (the ranked list stops at #" << *result.spreads_cut_at
                << ": the stop left no time for more designs' spreads across the scenarios)";
    }
    std::cerr << "\n";
    return kExitInterrupted;
  }
  if (plots.interrupted) {
    std::cerr << "interrupted: while drawing the plots; the tables are complete, no plot was "
                 "drawn\n";
    return kExitInterrupted;
  }
  if (result.counts.feasible == 0) {
    std::cerr << "no feasible design: " << no_feasible_reason(study, result.counts) << "\n";
    return kExitNothingFeasible;
  }
  return kExitOk;
}

}  // namespace

void setup_run(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Rank a study's feasible designs: sweep its grid, or search it with NLopt");
  sub->footer(
      "A grid study (\"search\": {\"method\": \"grid\"}, the default) evaluates every\n"
      "combination of its parameters' values; a real parameter's bare {\"from\", \"to\"} needs\n"
      "a \"step\" or \"count\" there. An NLopt study (\"search\": {\"method\": \"nlopt\"})\n"
      "optimises its bare intervals as continuous and finds the best buildable design\n"
      "without walking the grid. Either writes DIR/results.csv, results.json and report.md\n"
      "(with a \"report\" block also pareto.csv, plots and report.html), replacing what an\n"
      "earlier run wrote there; DIR is --out, else the study's name made a safe folder name.\n\n" +
      std::string(kExitCodesHelp));
  sub->add_option("study", opts->study, "Study JSON")->required();
  sub->add_option("--jobs,-j", opts->jobs, "Threads (default: every core)")
      ->check(CLI::Range(1u, 1024u));
  sub->add_option("--out,-o", opts->out,
                  "Output folder (default: the study's name as a folder here, made safe)");
  sub->add_option("--top", opts->top, "How many ranked designs to keep and show")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  sub->add_flag("--quiet,-q", opts->quiet, "No progress bar");
  sub->add_flag("--no-prune", opts->no_prune,
                "Evaluate every raw design instead of skipping those the geometric constraints "
                "reject (same results, far slower; for checking)");
  sub->add_flag("--plots", opts->plots,
                "Also draw PNG plots next to report.md (needs python3-matplotlib)");
  sub->add_flag("--html", opts->html,
                "Also write report.html next to report.md: the review as one self-contained page "
                "(needs libjs-chart.js)");
  sub->add_option("--max-designs", opts->max_designs, "Largest raw grid accepted (1e12)")
      ->check(kFinitePositive);
  sub->callback([opts, &exit_code] { exit_code = run_run(*opts); });
}

}  // namespace drivesweep::cli
