// `drivesweep import TEMPLATE.txt [--out DESIGN.json]`: the old calculator's input as a design
// JSON.

#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "drivesweep/io/design_writer.hpp"
#include "drivesweep/io/template_reader.hpp"
#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/study/study_loader.hpp"

namespace drivesweep::cli {
namespace {

struct ImportOptions {
  std::string template_file;
  std::optional<std::string> output;
};

int run_import(const ImportOptions& o) {
  const TemplateContents t = read_template(o.template_file);
  print_warnings(t.warnings);
  const std::string json = design_json(default_study_name(o.template_file), t.design, t.settings);
  if (!o.output) {
    std::cout << json;
    return kExitOk;
  }
  write_file_atomically(*o.output, json);
  std::cerr << "Wrote " << *o.output << "; run it with: drivesweep simulate " << *o.output << "\n";
  return kExitOk;
}

}  // namespace

void setup_import(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ImportOptions>();
  CLI::App* sub =
      app.add_subcommand("import", "Convert a DrivetrainInputTemplate.txt to a design JSON");
  sub->add_option("template", opts->template_file, "The old calculator's input file")->required();
  sub->add_option("--out,-o,--output", opts->output,
                  "Design JSON to write (default: standard output)");
  sub->callback([opts, &exit_code] { exit_code = run_import(*opts); });
}

}  // namespace drivesweep::cli
