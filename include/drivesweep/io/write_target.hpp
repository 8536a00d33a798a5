#pragma once
// Where a file written to a path lands, and how, whatever the path names: a new path or a
// regular file is replaced whole (a temporary file beside it, then a rename); a symlink's target
// is, the link kept; `-` (standard output), a character device (/dev/null, a terminal), a FIFO
// or an open descriptor (/dev/stdout, /dev/fd/N) is written in place, never renamed over.
// Anything else (a folder, a socket, a block device) is refused.

#include <filesystem>
#include <string_view>

namespace drivesweep {

// The name that stands for standard output.
inline constexpr std::string_view kStandardOutputName = "-";

enum class WriteMode {
  replace,   // write a temporary file beside `path`, then rename it over `path`
  in_place,  // open `path` for writing and write it: no rename
  standard_output,
};

struct WriteTarget {
  std::filesystem::path path;  // the file to replace or open: a symlink's target, resolved
  WriteMode mode = WriteMode::replace;
  bool append = false;  // in place: an open descriptor's regular file, written at its end
};

// Throws InputError "PATH: is a folder, not a file; cannot write a file there" (a socket, a
// block device, a symlink loop likewise), so that a run refuses before any work.
[[nodiscard]] WriteTarget write_target(const std::filesystem::path& path);

// Writes all of `content` to descriptor fd (retrying short writes and EINTR); the errno of the
// first failure, or 0.
[[nodiscard]] int write_all(int fd, std::string_view content) noexcept;

}  // namespace drivesweep
