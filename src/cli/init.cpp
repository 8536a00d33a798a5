// `drivesweep init NAME [--model physical] [--parts]`: a starting study for one's own robot.

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_layout.hpp"
#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/study/starting_study.hpp"

namespace drivesweep::cli {
namespace {

namespace fs = std::filesystem;

struct InitOptions {
  std::string name;
  std::string model = "spec";
  bool parts = false;
};

// NAME.json, or NAME when it already ends in .json.
fs::path study_path(const std::string& name) {
  return name.ends_with(".json") ? fs::path(name) : fs::path(name + ".json");
}

// Whatever is at `path`, a dangling symlink included, is never replaced.
void refuse_existing(const fs::path& path) {
  std::error_code ec;  // set for a path that is not there too
  if (fs::symlink_status(path, ec).type() != fs::file_type::not_found) {
    throw InputError(path.string() +
                     ": already exists; init never replaces a file (choose another NAME or move "
                     "the file away)");
  }
}

int run_init(const InitOptions& o) {
  const fs::path study_file = study_path(o.name);
  const std::string file_name = study_file.filename().string();
  const std::string stem = file_name.substr(0, file_name.size() - std::string(".json").size());
  if (stem.empty() || o.name.ends_with('/')) {
    throw InputError("init \"" + o.name + "\": NAME must name a file, e.g. my-robot");
  }
  StartingStudyOptions options{
      .name = stem,
      .model = o.model == "physical" ? DriveModel::physical : DriveModel::spec,
      .parts_file = std::nullopt};
  fs::path parts_file;
  if (o.parts) {
    parts_file = study_file.parent_path() / (stem + "-parts.json");
    options.parts_file = parts_file.filename().string();
  }
  refuse_existing(study_file);
  if (o.parts) refuse_existing(parts_file);
  if (o.parts) write_file_atomically(parts_file, readable_json(starting_parts()));
  try {
    write_file_atomically(study_file, readable_json(starting_study(options)));
  } catch (const OutputError&) {
    if (o.parts) {
      std::error_code ec;
      fs::remove(parts_file, ec);  // both files or neither
    }
    throw;
  }
  std::cout << "Wrote " << study_file.string();
  if (o.parts) std::cout << " and " << parts_file.string();
  std::cout << ": replace the values with your robot's (the description lists each parameter),\n"
            << "then: drivesweep validate " << study_file.string() << "\n      drivesweep run "
            << study_file.string() << "\n";
  return kExitOk;
}

}  // namespace

void setup_init(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<InitOptions>();
  CLI::App* sub = app.add_subcommand(
      "init", "Write a starting study NAME.json for your own robot (never replaces a file)");
  sub->add_option("name", opts->name, "The study to write: NAME.json, or NAME if it ends in .json")
      ->required();
  sub->add_option("--model", opts->model,
                  "spec (default, the spec's model) or physical (motor, ESC and pack resistances)")
      ->check(CLI::IsMember({"spec", "physical"}));
  sub->add_flag("--parts", opts->parts,
                "Choose among example parts in NAME-parts.json, written beside it, under a "
                "weight budget");
  sub->footer(
      "Every parameter is at its default, listed with its unit in the study's description. The "
      "study sweeps\nthe driven pulleys and wheels, keeps the robot level with synced wheels "
      "that can break traction,\nand ranks by the time to 16 ft: `drivesweep validate NAME.json` "
      "accepts it and `drivesweep run\nNAME.json` ranks its designs. Exit 2 when a file is "
      "already there.");
  sub->callback([opts, &exit_code] { exit_code = run_init(*opts); });
}

}  // namespace drivesweep::cli
