#pragma once
// Result files are written whole or not at all: to a temporary file in the same folder, then
// renamed over the target, so a failed or interrupted run never leaves a half-written file.

#include <filesystem>
#include <fstream>
#include <string_view>

#include "drivesweep/io/output_error.hpp"

namespace drivesweep {

// A file being written: stream() goes to a temporary file beside `path`; commit() flushes it and
// renames it over `path`. Destroyed without commit(), it removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);  // throws OutputError
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  [[nodiscard]] std::ostream& stream() noexcept { return out_; }
  void commit();  // throws OutputError

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Throws OutputError naming the path and the reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Creates `dir` if needed and checks that it is a writable folder; throws OutputError otherwise
// (for example when it is an existing regular file). Call before any work starts.
void prepare_output_folder(const std::filesystem::path& dir);

}  // namespace drivesweep
