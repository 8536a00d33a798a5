// drivesweep: robot drivetrain design from the shell. main() is the only catch point: it maps
// error types to exit codes and prints one line per problem.

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/lanes_switch.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/output_error.hpp"
#include "drivesweep/io/system_reason.hpp"

namespace {

// The system's reason standard output fails: a write that failed before (while the command
// printed) left no errno behind, so one more byte is tried, which fails the same way.
int standard_output_error() {
  std::clearerr(stdout);
  errno = 0;
  if (std::fputc('\n', stdout) == EOF || std::fflush(stdout) != 0) return errno != 0 ? errno : EIO;
  return EIO;
}

// What the command printed, flushed: a write that failed (a full disk, a closed terminal) is
// reported like any other (exit 3), not lost at exit. A code other than 0 or 1 stands, and a
// write failure already reported is not reported twice.
int flush_standard_output(int exit_code) {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!failed || exit_code == drivesweep::cli::kExitWriteFailed) return exit_code;  // said once
  std::cerr << "error: standard output: cannot write: "
            << drivesweep::system_reason(standard_output_error()) << "\n";
  return exit_code == drivesweep::cli::kExitOk || exit_code == drivesweep::cli::kExitNothingFeasible
             ? drivesweep::cli::kExitWriteFailed
             : exit_code;
}

int run_command(int argc, char** argv) {
  using namespace drivesweep;
  // A write past a file-size limit (ulimit -f) then fails with EFBIG and is reported like a full
  // disk (exit 3, the earlier results kept) instead of killing the run mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"drivesweep: sweep, rank and simulate robot drivetrain designs", "drivesweep"};
  if (!cli::apply_lanes_switch()) return cli::kExitBadInput;
  app.set_version_flag("--version", cli::version_text());
  app.require_subcommand(1);
  app.footer(cli::kExitCodesHelp);
  int exit_code = cli::kExitOk;
  cli::setup_simulate(app, exit_code);
  cli::setup_import(app, exit_code);
  cli::setup_init(app, exit_code);
  cli::setup_validate(app, exit_code);
  cli::setup_run(app, exit_code);
  cli::setup_fit(app, exit_code);
  cli::setup_list(app, exit_code);
  cli::setup_schema(app, exit_code);
  cli::setup_help(app, exit_code);
  cli::setup_version(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::RequiredError& e) {
    // `drivesweep frobnicate`: name the word that is not a command.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::cerr << "error: \"" << argv[1] << "\" is not a drivesweep command; the commands are "
                << cli::command_names(app) << " (drivesweep help)\n";
      return cli::kExitBadInput;
    }
    app.exit(e);
    return cli::kExitBadInput;
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return cli::kExitBadInput;
  } catch (const InputError& e) {
    for (const std::string& problem : e.problems()) std::cerr << "error: " << problem << "\n";
    return cli::kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kExitWriteFailed;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) { return flush_standard_output(run_command(argc, argv)); }
