#pragma once
// The subcommands of the drivesweep executable, one file each (CLI11 subcom_in_files).
// Each setup_x registers its options and a callback; the callback stores its exit code.

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace drivesweep::cli {

// Exit codes: 0 success, 1 nothing feasible (for fit: no fit to be trusted), 2 bad input or
// usage, 3 an output that cannot be written, 130 interrupted (kExitCodesHelp, docs/commands.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitNothingFeasible = 1;
inline constexpr int kExitNoTrustedFit = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitWriteFailed = 3;
inline constexpr int kExitInterrupted = 130;

// The exit codes as `drivesweep --help` lists them.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success, 1 nothing feasible (fit: no fit to be trusted), 2 bad input or\n"
    "usage, 3 an output folder or file could not be written (earlier results are kept), 130\n"
    "interrupted.";

// Accepts a finite number > 0 (CLI11's PositiveNumber lets NaN through).
inline const CLI::Validator kFinitePositive(
    [](std::string& text) {
      try {
        const double x = std::stod(text);
        if (x > 0.0 && x < 1e300) return std::string();
      } catch (const std::exception&) {
      }
      return "must be a finite number > 0, not " + text;
    },
    "POSITIVE");

// Prints each warning of an input (values allowed but unlikely) as "warning: ..." on stderr.
inline void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
}

// "simulate, import, ... and version": every command of `app`, in the order they were set up.
[[nodiscard]] std::string command_names(const CLI::App& app);

void setup_simulate(CLI::App& app, int& exit_code);
void setup_import(CLI::App& app, int& exit_code);
void setup_init(CLI::App& app, int& exit_code);  // `init NAME`: a starting study
void setup_validate(CLI::App& app, int& exit_code);
void setup_run(CLI::App& app, int& exit_code);
void setup_fit(CLI::App& app, int& exit_code);
void setup_list(CLI::App& app, int& exit_code);
void setup_schema(CLI::App& app, int& exit_code);
void setup_help(CLI::App& app, int& exit_code);     // `help [COMMAND]`, as --help
void setup_version(CLI::App& app, int& exit_code);  // `version`, as --version
// "drivesweep VERSION", and on a second line the batch kernel in use (`version`, --version).
[[nodiscard]] std::string version_text();

}  // namespace drivesweep::cli
