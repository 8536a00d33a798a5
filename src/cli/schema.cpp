// `drivesweep schema`: the JSON Schema of study and design files, for editors and other tools.

#include <iostream>

#include "cli/commands.hpp"
#include "drivesweep/study/study_schema.hpp"

namespace drivesweep::cli {

void setup_schema(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand(
      "schema", "Print the JSON Schema of study and design files (drivesweep schema > s.json)");
  sub->callback([&exit_code] {
    std::cout << study_schema().dump(2) << "\n";
    exit_code = kExitOk;
  });
}

}  // namespace drivesweep::cli
