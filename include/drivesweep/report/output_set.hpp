#pragma once
// The files of one run, replaced together: each is written whole into a hidden staging folder
// inside the output folder, and commit() moves them over the previous run's files only once
// every one of them was written. A run that fails while writing (a full disk, a file-size limit)
// leaves the previous run's files as they were, never a mix of the two runs. A staging folder
// left by a run that was killed (SIGKILL, a power cut) is removed by the next run in the folder.
// The folder's manifest (kManifestFile) lists the files the last run wrote; commit() removes
// those this run does not write again, and nothing else in the folder.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/io/output_error.hpp"

namespace drivesweep {

// The manifest: one file name a line, the files drivesweep's last commit() wrote in the folder.
inline constexpr std::string_view kManifestFile = ".drivesweep-files";

class OutputSet {
 public:
  // `dir` is the output folder (prepare_output_folder); the staging folder is made inside it,
  // so that every move is a rename within one file system, and named after this process:
  // staging folders of processes that are gone are removed first. Throws OutputError.
  explicit OutputSet(std::filesystem::path dir);
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();  // removes the staging folder and whatever commit() did not move

  [[nodiscard]] const std::filesystem::path& dir() const noexcept { return dir_; }

  // Writes `content` to the staged copy of dir()/name now. Throws OutputError naming
  // dir()/name when it cannot be written whole.
  void write(const std::string& name, std::string_view content);
  // The staging folder: another program may write the staged copy of dir()/name there, as
  // staging_folder()/name, and keep(name) adds it (OutputError when it is not there).
  [[nodiscard]] const std::filesystem::path& staging_folder() const noexcept { return staging_; }
  void keep(const std::string& name);

  // Removes the files the manifest lists that this run did not write, moves the staged files
  // into dir(), in the order they were added, and makes the manifest list them. A name that is
  // a symlink gets its target replaced (the link kept); a device or a FIFO is written in place
  // (write_target.hpp). Throws InputError, before moving anything, when a target is a folder
  // (or a socket, a block device); OutputError when a file cannot be written.
  void commit();

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  std::vector<std::string> staged_;  // names, in the order added
};

}  // namespace drivesweep
