#pragma once
// The one way drivesweep writes a file, whatever the path names (write_target.hpp): a regular
// file or a new path is written whole or not at all (a temporary file in the same folder, then
// renamed over it), so a failed or interrupted run never leaves a half-written file; a symlink's
// target is replaced so, the link kept; `-`, a device or a FIFO is written in place.

#include <filesystem>
#include <sstream>
#include <string_view>

#include "drivesweep/io/output_error.hpp"
#include "drivesweep/io/write_target.hpp"

namespace drivesweep {

// A file being written: stream() collects its contents; commit() writes them to the target
// (write_target). The constructor checks the path and, for a file to replace, makes the
// temporary file (so that a path that cannot be written fails before any work). Destroyed
// without commit(), it removes the temporary file and writes nothing.
class AtomicFile {
 public:
  // Throws InputError for a path no file can be written to (a folder), OutputError when the
  // file cannot be made or opened.
  explicit AtomicFile(std::filesystem::path path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  [[nodiscard]] std::ostream& stream() noexcept { return out_; }
  void commit();  // throws OutputError

 private:
  void write_in_place(std::string_view content);
  void replace(std::string_view content);

  std::filesystem::path path_;  // as given (messages name it)
  WriteTarget target_;
  std::filesystem::path tmp_;  // replace: the temporary file beside target_.path
  int fd_ = -1;                // the temporary file, or the file written in place
  std::ostringstream out_;
  bool committed_ = false;
};

// Writes `content` to `path` as AtomicFile does. Throws InputError or OutputError naming the
// path and the reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Creates `dir` if needed and checks that it is a writable folder; throws OutputError otherwise
// (for example when it is an existing regular file), InputError for an empty name or a dangling
// symlink. Call before any work starts.
void prepare_output_folder(const std::filesystem::path& dir);

}  // namespace drivesweep
