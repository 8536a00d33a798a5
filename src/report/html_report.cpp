#include "drivesweep/report/html_report.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "drivesweep/report/html_markdown.hpp"
#include "drivesweep/report/html_report_assets.hpp"
#include "drivesweep/report/ranked_table.hpp"
#include "drivesweep/report/report_markdown.hpp"

namespace drivesweep {
namespace {

constexpr std::string_view kRankedHeading = "## Ranked designs\n";
constexpr std::string_view kPlotsHeading = "## Plots\n";

// report.md without its "## Plots" section (the page draws the charts itself), split after the
// ranked designs' section, where the charts go.
struct MarkdownParts {
  std::string before_charts, after_charts;
};
MarkdownParts markdown_parts(std::string markdown) {
  if (const std::size_t plots = markdown.find(kPlotsHeading); plots != std::string::npos) {
    const std::size_t next = markdown.find("\n## ", plots);
    markdown.erase(plots, next == std::string::npos ? std::string::npos : next + 1 - plots);
  }
  std::size_t split = markdown.find(kRankedHeading);
  if (split != std::string::npos) split = markdown.find("\n## ", split + kRankedHeading.size());
  if (split == std::string::npos) return {markdown, {}};
  return {markdown.substr(0, split + 1), markdown.substr(split + 1)};
}

// The baseline as a row under the ranked table, in its columns (an uncertain study's table has
// columns across the scenarios that a baseline has not).
std::vector<HtmlTableFooter> ranked_footer(const Study& study, const SweepResult& result) {
  if (!study.baseline || !result.baseline || study.uncertainty) return {};
  return {{"Ranked designs",
           "baseline",
           {ranked_row(study, "baseline", study.baseline->design,
                       result.baseline->evaluation.metrics)}}};
}

// A link to each section, from the headings (the charts after the ranked designs).
std::string navigation(const std::string& markdown) {
  std::string links;
  std::istringstream lines(markdown);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("## ", 0) != 0) continue;
    const std::string heading = line.substr(3);
    links += "<a href=\"#" + html_slug(heading) + "\">" + html_escape(heading) + "</a>\n";
    if (heading == "Ranked designs") links += "<a href=\"#charts\">Charts</a>\n";
  }
  return "<nav>\n" + links + "</nav>\n";
}

// A chart per plot of the data, each with its title and caption, then what was not drawn.
std::string charts_section(const PlotPlan& plan, const SweepResult& result) {
  std::ostringstream out;
  out << "<section id=\"charts\">\n<h2>Charts</h2>\n";
  if (result.interrupted) {
    out << "<p>Not drawn: the run was interrupted; charts are drawn for a complete run "
           "only.</p>\n";
  } else if (!plan.images.empty()) {
    out << "<p class=\"hint\">Hover a point or a line to see its design; click a row of the "
           "ranked table, a point of the Pareto front or a box of the spread, to select that "
           "design (click again to drop it): the speed and distance charts overlay the selected "
           "designs' curves and the baseline's.</p>\n"
           "<noscript><p>The charts need JavaScript; every table of this page is complete "
           "without it.</p></noscript>\n"
           "<div id=\"selection\" data-selected=\"\" data-pareto=\"\"></div>\n";
  }
  out << "<div class=\"chart-grid\">\n";
  for (std::size_t k = 0; k < plan.images.size(); ++k) {
    const PlotImage& image = plan.images[k];
    out << "<figure class=\"chart\" id=\"figure-" << k << "\">\n<h3>" << html_escape(image.title)
        << "</h3>\n<div class=\"chart-box\"><canvas id=\"chart-" << k << "\" role=\"img\" "
        << "aria-label=\"" << html_escape(image.title) << "\"></canvas></div>\n<figcaption>"
        << html_escape(image.caption) << "</figcaption>\n</figure>\n";
  }
  out << "</div>\n";
  if (!plan.skipped.empty()) {
    out << "<ul class=\"skipped\">\n";
    for (const std::string& s : plan.skipped)
      out << "<li>Not drawn: " << html_escape(s) << "</li>\n";
    out << "</ul>\n";
  }
  out << "</section>\n";
  return out.str();
}

// Text that an inlined <script> may hold: nothing that ends the element early.
bool fits_in_script(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("</script") == std::string::npos && lower.find("<!--") == std::string::npos;
}

// The plot data as JSON inside <script>: "</" written "<\/", the same JSON value.
std::string script_json(const nlohmann::ordered_json& data) {
  std::string json = data.dump();
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

// The library without a closing source-map comment (it names a file beside the library).
std::string without_source_map(std::string js) {
  const std::size_t map = js.rfind("//# sourceMappingURL=");
  if (map != std::string::npos) js.erase(map);
  return js;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return in ? s.str() : std::string();
}

}  // namespace

std::vector<std::filesystem::path> chart_js_candidates() {
  if (const char* s = std::getenv("DRIVESWEEP_CHART_JS"); s != nullptr && *s != '\0') {
    return {s};
  }
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back(exe.parent_path() / ".." / "share" / "javascript" / "chart.js" / "chart.min.js");
  }
  out.emplace_back("/usr/share/javascript/chart.js/chart.min.js");
  return out;
}

std::string html_report(const Study& study, const SweepResult& result, const DesignReview& review,
                        const PlotPlan& plan, std::string_view chart_js) {
  const std::string markdown = report_markdown(study, result, review, PlotOutcome{});
  const MarkdownParts parts = markdown_parts(markdown);
  const auto footer = ranked_footer(study, result);
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      << "<title>" << html_escape(study.name) << ": design review</title>\n"
      << "<style>\n"
      << kHtmlReportStyle << "</style>\n</head>\n<body>\n"
      << navigation(parts.before_charts + parts.after_charts) << "<main>\n";
  if (result.counts.feasible == 0) {
    out << "<p class=\"alert\" id=\"nothing-feasible\"><strong>No feasible design</strong>: "
        << html_escape(no_feasible_reason(study, result.counts)) << ".</p>\n";
  }
  out << markdown_to_html(parts.before_charts, footer) << charts_section(plan, result)
      << markdown_to_html(parts.after_charts, footer) << "</main>\n"
      << "<script type=\"application/json\" id=\"plot-data\">" << script_json(plan.data)
      << "</script>\n<script>\n"
      << chart_js << "\n</script>\n<script>\n"
      << kHtmlReportScriptTables << kHtmlReportScriptCharts << "</script>\n</body>\n</html>\n";
  return out.str();
}

HtmlOutcome write_html_report(const Study& study, const SweepResult& result,
                              const DesignReview& review, OutputSet& files) {
  HtmlOutcome outcome;
  if (!study.report.html) return outcome;
  outcome.requested = true;
  std::string chart_js;
  const auto candidates = chart_js_candidates();
  for (const std::filesystem::path& p : candidates) {
    chart_js = read_file(p);
    if (!chart_js.empty()) break;
  }
  if (chart_js.empty()) {
    std::string tried;
    for (const std::filesystem::path& p : candidates)
      tried += (tried.empty() ? "" : ", ") + p.string();
    outcome.problem = "Chart.js not found (looked for " + tried + "): " + kChartJsInstall;
    return outcome;
  }
  chart_js = without_source_map(std::move(chart_js));
  if (!fits_in_script(chart_js)) {
    outcome.problem = "the Chart.js found cannot be inlined (it holds \"</script\" or \"<!--\")";
    return outcome;
  }
  PlotPlan plan;
  if (result.interrupted) {
    plan.data["study"] = study.name;
    plan.data["plots"] = nlohmann::ordered_json::array();
  } else {
    plan = plan_plots(study, result, review);
  }
  files.write(kHtmlReportFile, html_report(study, result, review, plan, chart_js));
  outcome.written = true;
  return outcome;
}

std::string describe_html_report(const HtmlOutcome& html) {
  return html.written ? std::string("Wrote ") + kHtmlReportFile + "\n" : std::string();
}

std::string html_warning(const HtmlOutcome& html) {
  if (!html.requested || html.written) return {};
  return std::string("warning: ") + kHtmlReportFile + " not written: " + html.problem +
         ". The other files were written; the run does not fail for this.\n";
}

}  // namespace drivesweep
