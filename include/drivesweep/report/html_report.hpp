#pragma once
// report.html: the design review as one self-contained page for a browser. It holds report.md's
// sections as plain HTML tables (readable with scripts off), the plot data as one inlined JSON
// block (the content of plot-data.json, from plan_plots), Chart.js inlined from Debian's
// libjs-chart.js, and a script that draws the charts and makes the tables sortable, the ranked
// table filterable, and designs selectable from the table or the Pareto front. Nothing in the
// page refers to another file or the network; its bytes depend on the study and run alone.
//
// Chart.js is read when the page is written, first match wins:
//   1. $DRIVESWEEP_CHART_JS alone when it is set (the tests point it at a missing file);
//   2. <folder of the drivesweep executable>/../share/javascript/chart.js/chart.min.js;
//   3. /usr/share/javascript/chart.js/chart.min.js (where libjs-chart.js installs it).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/output_set.hpp"
#include "drivesweep/report/plot_data.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"

namespace drivesweep {

inline constexpr const char* kHtmlReportFile = "report.html";
// The command that installs Chart.js, as the message names it.
inline constexpr const char* kChartJsInstall = "apt-get install libjs-chart.js";

// The Chart.js files tried, in order (see above).
[[nodiscard]] std::vector<std::filesystem::path> chart_js_candidates();

struct HtmlOutcome {
  bool requested = false;
  bool written = false;
  std::string problem;  // requested and not written: one line, how to install what is missing
};

// The page. `plan` is the run's plot plan (plan_plots), empty for an interrupted run;
// `chart_js` the library's source.
[[nodiscard]] std::string html_report(const Study& study, const SweepResult& result,
                                      const DesignReview& review, const PlotPlan& plan,
                                      std::string_view chart_js);

// Stages report.html in `files` when study.report.html asks for it. A missing Chart.js does not
// fail the run: the outcome says so. Throws OutputError when the page cannot be written.
[[nodiscard]] HtmlOutcome write_html_report(const Study& study, const SweepResult& result,
                                            const DesignReview& review, OutputSet& files);

// "Wrote report.html\n", or "".
[[nodiscard]] std::string describe_html_report(const HtmlOutcome& html);
// One "warning: ..." line when the page was asked for and not written, else "".
[[nodiscard]] std::string html_warning(const HtmlOutcome& html);

}  // namespace drivesweep
