// drivesweep: robot drivetrain design from the shell. main() is the only catch point: it maps
// error types to exit codes and prints one line per problem.

#include <csignal>
#include <iostream>

#include "cli/commands.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/output_error.hpp"

int main(int argc, char** argv) {
  using namespace drivesweep;
  // A write past a file-size limit (ulimit -f) then fails with EFBIG and is reported like a full
  // disk (exit 3, the earlier results kept) instead of killing the run mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"drivesweep: sweep, rank and simulate robot drivetrain designs", "drivesweep"};
  app.set_version_flag("--version", std::string("drivesweep ") + DRIVESWEEP_VERSION);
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
