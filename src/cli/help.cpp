// `drivesweep help [COMMAND]` and `drivesweep version`: --help and --version as commands.

#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/lanes_switch.hpp"
#include "drivesweep/io/input_error.hpp"

namespace drivesweep::cli {
namespace {

// The command `name` names, or nullptr.
const CLI::App* find_command(const CLI::App& app, const std::string& name) {
  const auto found =
      app.get_subcommands([&](const CLI::App* sub) { return sub->get_name() == name; });
  return found.empty() ? nullptr : found.front();
}

}  // namespace

std::string command_names(const CLI::App& app) {
  const auto commands = app.get_subcommands([](const CLI::App*) { return true; });
  std::string out;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == commands.size() ? " and " : ", ") + commands[i]->get_name();
  }
  return out;
}

void setup_help(CLI::App& app, int& exit_code) {
  auto command = std::make_shared<std::optional<std::string>>();
  CLI::App* sub =
      app.add_subcommand("help", "Show this help, or a command's (drivesweep help run)");
  sub->add_option("command", *command, "The command to explain");
  sub->callback([&app, command, &exit_code] {
    if (!*command) {  // app.help() would show the help of `help`, the command being run
      std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
    } else if (const CLI::App* named = find_command(app, **command); named != nullptr) {
      std::cout << named->help(app.get_name());
    } else {
      throw InputError("help " + **command + ": not a drivesweep command; the commands are " +
                       command_names(app));
    }
    exit_code = kExitOk;
  });
}

std::string version_text() {
  return std::string("drivesweep ") + DRIVESWEEP_VERSION + "\nlanes: " + describe_lanes();
}

void setup_version(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("version", "Show drivesweep's version (as --version)");
  sub->callback([&exit_code] {
    std::cout << version_text() << "\n";
    exit_code = kExitOk;
  });
}

}  // namespace drivesweep::cli
