#pragma once
// What became of a run's plots, for report.md and the console.

#include <string>
#include <vector>

namespace drivesweep {

struct PlotImage {
  std::string file;     // the PNG's name, in the output folder
  std::string title;    // alt text and heading
  std::string caption;  // what it shows and how to read it
};

struct PlotOutcome {
  bool requested = false;
  std::vector<PlotImage> images;     // drawn, in report order
  std::vector<std::string> skipped;  // plots not drawn for a reason of the data, one line each
  std::string problem;       // set: the plotting tool failed or is missing and no PNG was drawn
  bool interrupted = false;  // the run was stopped while the plots were drawn (problem says so)
  std::string data_file;     // the plot data beside the PNGs, to draw them again by hand
  std::string script;        // scripts/plot.py as found, for the command that draws them by hand
};

}  // namespace drivesweep
