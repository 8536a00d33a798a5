#pragma once
// The style sheet and the script report.html inlines (html_report.hpp): the script reads the
// page's JSON block (id "plot-data") and its tables, and draws the charts with Chart.js.

namespace drivesweep {

extern const char* const kHtmlReportStyle;
// The page's one script in two halves, written one after the other: the tables and the
// selection (html_report_assets.cpp), then the charts and the wiring
// (html_report_charts_script.cpp).
extern const char* const kHtmlReportScriptTables;
extern const char* const kHtmlReportScriptCharts;

}  // namespace drivesweep
