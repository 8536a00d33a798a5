#include "drivesweep/report/output_set.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include "drivesweep/io/system_reason.hpp"
#include "drivesweep/report/atomic_file.hpp"

namespace drivesweep {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw OutputError(path.string() + ": " + what);
}

// Writes all of `content` to a new file at `path`; the errno of the first failure, or 0.
int write_new_file(const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  int err = 0;
  for (std::size_t done = 0; done < content.size() && err == 0;) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno != EINTR) {
      err = errno;
    } else if (n > 0) {
      done += static_cast<std::size_t>(n);
    }
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  return err;
}

}  // namespace

OutputSet::OutputSet(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::string pattern = (dir_ / ".drivesweep-staging-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    const int err = errno;
    fail(dir_, "cannot create a folder here: " + system_reason(err));
  }
  staging_ = pattern;
}

OutputSet::~OutputSet() {
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

void OutputSet::write(const std::string& name, std::string_view content) {
  const int err = write_new_file(staging_ / name, content);
  if (err != 0) fail(dir_ / name, "cannot write: " + system_reason(err));
  staged_.push_back(name);
}

void OutputSet::keep(const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(staging_ / name, ec)) fail(dir_ / name, "not written");
  staged_.push_back(name);
}

void OutputSet::remove_on_commit(const std::string& name) { to_remove_.push_back(name); }

void OutputSet::commit() {
  for (const std::string& name : staged_) {
    std::error_code ec;
    if (std::filesystem::is_directory(dir_ / name, ec)) {
      fail(dir_ / name, "is a folder; cannot replace it with a file");
    }
  }
  for (const std::string& name : to_remove_) {
    if (std::find(staged_.begin(), staged_.end(), name) != staged_.end()) continue;
    std::error_code ec;
    std::filesystem::remove(dir_ / name, ec);
  }
  for (const std::string& name : staged_) {
    if (std::rename((staging_ / name).c_str(), (dir_ / name).c_str()) != 0) {
      const int err = errno;
      fail(dir_ / name, "cannot replace: " + system_reason(err));
    }
  }
  staged_.clear();
  to_remove_.clear();
}

}  // namespace drivesweep
