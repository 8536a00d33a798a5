#pragma once
// Runs scripts/plot.py (Python 3 with Debian's python3-matplotlib) on a run's plot data.
//
// The script is found, first match wins:
//   1. $DRIVESWEEP_PLOT_SCRIPT;
//   2. <folder of the drivesweep executable>/../share/drivesweep/plot.py (an installed copy);
//   3. <source tree>/scripts/plot.py (the DRIVESWEEP_SOURCE_DIR compile definition).
// The interpreter: $DRIVESWEEP_PYTHON alone when it is set (the tests point it at a missing
// or matplotlib-less interpreter to check the message), else /usr/bin/python3 (where Debian's
// python3-matplotlib installs) and then python3 on PATH, the first that has matplotlib.
// The script's exit code 3 means "matplotlib is missing" (scripts/plot.py).

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace drivesweep {

// The command that installs the plotting tool, as the messages name it.
inline constexpr const char* kPlotToolInstall = "apt-get install python3-matplotlib";

struct PlotRun {
  bool ok = false;
  bool interrupted = false;  // `stop` was set while the script ran; it was terminated
  std::string problem;       // !ok: one line, saying how to install the tool where it is missing
  std::string interpreter;   // the interpreter that ran the script
  std::string script;        // the script found, if any
};

// Draws the PNGs `data_file` asks for into `out_dir`. Never throws for a missing tool. When
// `stop` (may be null) is set while the script runs, the script is terminated at once.
[[nodiscard]] PlotRun run_plot_script(const std::filesystem::path& data_file,
                                      const std::filesystem::path& out_dir,
                                      const std::atomic<bool>* stop);

// The candidate scripts and interpreters, in the order they are tried (see above).
[[nodiscard]] std::vector<std::filesystem::path> plot_script_candidates();
[[nodiscard]] std::vector<std::string> python_candidates();

}  // namespace drivesweep
