#pragma once
// The style sheet and the script report.html inlines (html_report.hpp): the script reads the
// page's JSON block (id "plot-data") and its tables, and draws the charts with Chart.js.

namespace drivesweep {

extern const char* const kHtmlReportStyle;
extern const char* const kHtmlReportScript;

}  // namespace drivesweep
