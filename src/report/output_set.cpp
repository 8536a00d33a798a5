#include "drivesweep/report/output_set.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "drivesweep/io/system_reason.hpp"
#include "drivesweep/io/write_target.hpp"
#include "drivesweep/report/atomic_file.hpp"

namespace drivesweep {
namespace {

// A staging folder is named after the process that made it: .drivesweep-staging-PID-XXXXXX.
constexpr std::string_view kStagingPrefix = ".drivesweep-staging-";

// The staging folders in `dir` whose process is gone (killed before it could remove its own):
// removed. A live process's (a run writing into the same folder) is left alone.
void remove_abandoned_staging(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(kStagingPrefix)) continue;
    const char* first = name.data() + kStagingPrefix.size();
    const char* last = name.data() + name.size();
    pid_t pid = 0;
    const auto [end, error] = std::from_chars(first, last, pid);
    if (error != std::errc() || end == last || *end != '-' || pid <= 0) continue;
    if (::kill(pid, 0) != 0 && errno == ESRCH) std::filesystem::remove_all(entry.path(), ec);
  }
}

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

// The file names the folder's manifest lists, or none. A line that is not a plain file name of
// the folder (a path, "..", the manifest itself, a staging folder) is ignored: commit() removes
// only files in the folder.
std::vector<std::string> manifest_names(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::ifstream in(dir / kManifestFile);
  for (std::string line; std::getline(in, line);) {
    const bool plain = !line.empty() && line != "." && line != ".." &&
                       line.find('/') == std::string::npos && line.find('\0') == std::string::npos;
    if (plain && line != kManifestFile && !line.starts_with(kStagingPrefix)) names.push_back(line);
  }
  return names;
}

// Writes the manifest listing `names` beside the staged files and moves it into `dir`.
void write_manifest(const std::filesystem::path& staging, const std::filesystem::path& dir,
                    const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += name + "\n";
  const std::filesystem::path staged = staging / kManifestFile;
  std::error_code ec;
  std::filesystem::remove(staged, ec);
  if (const int err = write_new_file(staged, text); err != 0) {
    fail(dir / kManifestFile, "cannot write: " + system_reason(err));
  }
  if (std::rename(staged.c_str(), (dir / kManifestFile).c_str()) != 0) {
    const int err = errno;
    fail(dir / kManifestFile, "cannot replace: " + system_reason(err));
  }
}

// The staged copy of `shown`, read back to be written where it goes.
std::string staged_content(const std::filesystem::path& staged,
                           const std::filesystem::path& shown) {
  std::ifstream in(staged, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || in.bad()) fail(shown, "cannot read its staged copy back");
  return std::move(text).str();
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

OutputSet::OutputSet(std::filesystem::path dir) : dir_(std::move(dir)) {
  remove_abandoned_staging(dir_);
  std::string pattern =
      (dir_ / (std::string(kStagingPrefix) + std::to_string(::getpid()) + "-XXXXXX")).string();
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

void OutputSet::commit() {
  // Where each file goes (a folder in the way refused), before anything moves: a file of the
  // folder is renamed into it; a symlink's target elsewhere, a device or a FIFO is written as
  // AtomicFile writes it.
  std::vector<bool> renamed;
  for (const std::string& name : staged_) {
    const WriteTarget target = write_target(dir_ / name);
    renamed.push_back(target.mode == WriteMode::replace && target.path == dir_ / name);
  }
  // Until every file is in place the manifest lists both runs' files, so that a run killed on
  // the way leaves none that the next run would not remove.
  const std::vector<std::string> earlier = manifest_names(dir_);
  std::vector<std::string> both = staged_;
  for (const std::string& name : earlier) {
    if (!contains(both, name)) both.push_back(name);
  }
  write_manifest(staging_, dir_, both);
  for (const std::string& name : earlier) {
    if (contains(staged_, name)) continue;
    std::error_code ec;
    const auto type = std::filesystem::symlink_status(dir_ / name, ec).type();
    if (type == std::filesystem::file_type::regular ||
        type == std::filesystem::file_type::symlink) {
      std::filesystem::remove(dir_ / name, ec);
    }
  }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const std::string& name = staged_[i];
    if (!renamed[i]) {
      write_file_atomically(dir_ / name, staged_content(staging_ / name, dir_ / name));
    } else if (std::rename((staging_ / name).c_str(), (dir_ / name).c_str()) != 0) {
      const int err = errno;
      fail(dir_ / name, "cannot replace: " + system_reason(err));
    }
  }
  write_manifest(staging_, dir_, staged_);
  staged_.clear();
}

}  // namespace drivesweep
