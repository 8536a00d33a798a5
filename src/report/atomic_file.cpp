#include "drivesweep/report/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "drivesweep/io/system_reason.hpp"

namespace drivesweep {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw OutputError(path.string() + ": " + what);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  const std::filesystem::path dir = path_.parent_path();
  std::string pattern = (dir / ("." + path_.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    const int err = errno;
    fail(path_, "cannot create a file here: " + system_reason(err));
  }
  ::fchmod(fd, 0644);
  ::close(fd);
  tmp_ = pattern;
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    std::filesystem::remove(tmp_);
    fail(path_, "cannot write");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  out_.close();
  if (!out_) fail(path_, "cannot write (disk full?)");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    fail(path_, "cannot replace: " + system_reason(err));
  }
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

void prepare_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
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
