#include "drivesweep/report/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/system_reason.hpp"

namespace drivesweep {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw OutputError(path.string() + ": " + what);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), target_(write_target(path_)) {
  if (target_.mode == WriteMode::standard_output) return;
  if (target_.mode == WriteMode::in_place) {
    const int flags = O_WRONLY | O_CLOEXEC | (target_.append ? O_APPEND : 0);
    fd_ = ::open(target_.path.c_str(), flags);
    if (fd_ < 0) {
      const int err = errno;
      fail(path_, "cannot open for writing: " + system_reason(err));
    }
    return;
  }
  const std::filesystem::path& file = target_.path;
  std::string pattern =
      (file.parent_path() / ("." + file.filename().string() + ".tmp-XXXXXX")).string();
  fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    fail(path_, "cannot create a file here: " + system_reason(err));
  }
  ::fchmod(fd_, 0644);
  tmp_ = pattern;
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  const std::string content = std::move(out_).str();
  switch (target_.mode) {
    case WriteMode::standard_output:
      errno = 0;
      std::cout.write(content.data(), static_cast<std::streamsize>(content.size()));
      std::cout.flush();
      if (!std::cout || std::fflush(stdout) != 0) {
        const int err = errno;
        fail("standard output", "cannot write: " + system_reason(err != 0 ? err : EIO));
      }
      break;
    case WriteMode::in_place:
      write_in_place(content);
      break;
    case WriteMode::replace:
      replace(content);
      break;
  }
  committed_ = true;
}

void AtomicFile::write_in_place(std::string_view content) {
  int err = write_all(fd_, content);
  if (::close(fd_) != 0 && err == 0) err = errno;
  fd_ = -1;
  if (err != 0) fail(path_, "cannot write: " + system_reason(err));
}

void AtomicFile::replace(std::string_view content) {
  int err = write_all(fd_, content);
  if (::close(fd_) != 0 && err == 0) err = errno;
  fd_ = -1;
  if (err != 0) fail(path_, "cannot write: " + system_reason(err));
  if (std::rename(tmp_.c_str(), target_.path.c_str()) != 0) {
    err = errno;
    fail(path_, "cannot replace: " + system_reason(err));
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

void prepare_output_folder(const std::filesystem::path& dir) {
  if (dir.empty()) {
    throw InputError("--out \"\": an empty folder name; give --out a folder");
  }
  std::error_code ec;
  const auto link = std::filesystem::symlink_status(dir, ec);
  if (link.type() == std::filesystem::file_type::symlink && !std::filesystem::exists(dir, ec)) {
    const std::filesystem::path to = std::filesystem::read_symlink(dir, ec);
    throw InputError(dir.string() + ": a symlink to \"" + to.string() +
                     "\", which does not exist; make that folder or give --out another");
  }
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    fail(dir, "exists and is not a folder; give --out a folder");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(dir, "cannot create the output folder: " + system_reason(ec));
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    const int err = errno;
    fail(dir, "output folder is not writable: " + system_reason(err));
  }
}

}  // namespace drivesweep
