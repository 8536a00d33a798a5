#include "drivesweep/io/write_target.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/system_reason.hpp"

namespace drivesweep {
namespace {

namespace fs = std::filesystem;

// As the kernel's own limit on the links followed in one lookup (ELOOP past it).
constexpr int kMaxLinksFollowed = 40;

[[noreturn]] void refuse(const fs::path& path, const std::string& what) {
  throw InputError(path.string() + ": " + what + "; cannot write a file there");
}

// Whether `link` is an entry of a process's descriptor table (/proc/PID/fd/N, also reached
// as /dev/fd/N or /dev/stdout): its target is an open file, which may have no path at all.
bool is_descriptor_link(const fs::path& link) {
  std::error_code ec;
  const fs::path folder = fs::canonical(link.parent_path().empty() ? "." : link.parent_path(), ec);
  if (ec || folder.filename() != "fd") return false;
  const fs::path process = folder.parent_path();
  return process.parent_path() == "/proc";
}

// What the object at `path` (links followed, as open() follows them) is to a writer; refuses
// the kinds no file can be written to.
WriteMode mode_of(const fs::path& shown, mode_t kind) {
  if (S_ISREG(kind)) return WriteMode::replace;
  if (S_ISCHR(kind) || S_ISFIFO(kind)) return WriteMode::in_place;
  if (S_ISDIR(kind)) refuse(shown, "is a folder, not a file");
  if (S_ISSOCK(kind)) refuse(shown, "is a socket, not a file");
  if (S_ISBLK(kind)) refuse(shown, "is a block device, not a file");
  refuse(shown, "is not a file");
}

}  // namespace

WriteTarget write_target(const fs::path& path) {
  if (path.native() == kStandardOutputName) return {path, WriteMode::standard_output};
  if (path.empty())
    throw InputError("\"\": an empty path; give a file path (or - for standard output)");
  fs::path at = path;
  for (int links = 0; links <= kMaxLinksFollowed; ++links) {
    struct stat st {};
    if (::lstat(at.c_str(), &st) != 0) {
      const int err = errno;
      if (err == ENOENT) return {at, WriteMode::replace};  // a new file (its folder may be missing)
      if (err == ENOTDIR) refuse(path, "a folder on the way is a file");
      return {at, WriteMode::replace};  // the write reports the reason (permission, ...)
    }
    if (!S_ISLNK(st.st_mode)) return {at, mode_of(path, st.st_mode)};
    if (is_descriptor_link(at)) {
      struct stat target {};
      if (::stat(at.c_str(), &target) != 0) {
        const int err = errno;
        refuse(path, "names an open file that cannot be reached: " + system_reason(err));
      }
      const WriteMode mode = mode_of(path, target.st_mode);
      return {at, WriteMode::in_place, mode == WriteMode::replace};
    }
    std::error_code ec;
    const fs::path to = fs::read_symlink(at, ec);
    if (ec) refuse(path, "a symlink that cannot be read: " + system_reason(ec));
    at = to.is_absolute() ? to : at.parent_path() / to;
  }
  refuse(path, "a symlink that leads to itself (a loop)");
}

int write_all(int fd, std::string_view content) noexcept {
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace drivesweep
