// The one writer (report/atomic_file.hpp over io/write_target.hpp) on every kind of path: a new
// path and a regular file are replaced whole; a symlink keeps being a link and its target gets
// the content; a character device and a FIFO are written in place and stay what they were; a
// full device fails with the system's reason; a folder is refused as bad input. As root, the
// devices are nodes the test makes in its own folder (mknod), never the system's /dev/null.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/write_target.hpp"
#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/report/output_set.hpp"

namespace drivesweep {
namespace {

namespace fs = std::filesystem;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class WriteTargetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("drivesweep-write-target-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A character device like /dev/null (1, 3) or /dev/full (1, 7): the system's own when not
  // root (it cannot be replaced then), else a node made here (skips when that is not allowed).
  fs::path character_device(const char* name, unsigned minor) {
    if (::geteuid() != 0) return fs::path("/dev") / name;
    const fs::path node = dir_ / name;
    if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, minor)) != 0) return {};
    return node;
  }

  // The files of the test's folder, none of them temporary.
  bool no_temporary_file() const {
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
    }
    return true;
  }

  fs::path dir_;
};

bool is_character_device(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

TEST_F(WriteTargetTest, ANewPathAndARegularFileAreReplacedWhole) {
  write_file_atomically(dir_ / "new.csv", "first\n");
  EXPECT_EQ(contents(dir_ / "new.csv"), "first\n");
  write_file_atomically(dir_ / "new.csv", "second\n");
  EXPECT_EQ(contents(dir_ / "new.csv"), "second\n");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir_ / "new.csv")));
  EXPECT_TRUE(no_temporary_file());
}

TEST_F(WriteTargetTest, ASymlinkStaysALinkAndItsTargetGetsTheContent) {
  fs::create_directory(dir_ / "elsewhere");
  std::ofstream(dir_ / "elsewhere" / "real.csv") << "old\n";
  fs::create_symlink("elsewhere/real.csv", dir_ / "link.csv");  // relative to the link's folder
  write_file_atomically(dir_ / "link.csv", "new\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
  EXPECT_EQ(fs::read_symlink(dir_ / "link.csv"), "elsewhere/real.csv");
  EXPECT_EQ(contents(dir_ / "elsewhere" / "real.csv"), "new\n");
}

TEST_F(WriteTargetTest, ADanglingSymlinkGetsItsTargetMade) {
  fs::create_symlink(dir_ / "made.csv", dir_ / "dangling.csv");
  write_file_atomically(dir_ / "dangling.csv", "made\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.csv"));
  EXPECT_EQ(contents(dir_ / "made.csv"), "made\n");
}

TEST_F(WriteTargetTest, ACharacterDeviceIsWrittenInPlaceAndStaysADevice) {
  const fs::path null = character_device("null", 3);
  if (null.empty()) GTEST_SKIP() << "mknod is not permitted here";
  write_file_atomically(null, "nothing to keep\n");
  EXPECT_TRUE(is_character_device(null));
  EXPECT_EQ(write_target(null).mode, WriteMode::in_place);
}

TEST_F(WriteTargetTest, AFifoIsWrittenInPlaceToItsReader) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // The reader opens the FIFO (which waits for the writer) and reads to its end.
  std::future<std::string> read = std::async(std::launch::async, [&] { return contents(fifo); });
  write_file_atomically(fifo, "through the pipe\n");
  EXPECT_EQ(read.get(), "through the pipe\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_TRUE(no_temporary_file());
}

TEST_F(WriteTargetTest, AFullDeviceFailsWithTheSystemsReason) {
  const fs::path full = character_device("full", 7);
  if (full.empty()) GTEST_SKIP() << "mknod is not permitted here";
  std::string error;
  try {
    write_file_atomically(full, "no room\n");
  } catch (const OutputError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, full.string() + ": cannot write: no space left on device");
  EXPECT_TRUE(is_character_device(full));
}

TEST_F(WriteTargetTest, AFolderIsRefusedAsBadInput) {
  fs::create_directory(dir_ / "a-folder");
  std::string error;
  try {
    write_file_atomically(dir_ / "a-folder", "x\n");
  } catch (const InputError& e) {
    error = e.problems().front();
  }
  EXPECT_EQ(error,
            (dir_ / "a-folder").string() + ": is a folder, not a file; cannot write a file there");
  EXPECT_TRUE(fs::is_directory(dir_ / "a-folder"));
  EXPECT_TRUE(no_temporary_file());
}

TEST_F(WriteTargetTest, DescriptorLinksAreWrittenInPlace) {
  // /dev/stdout is a link to /proc/self/fd/1, whatever that is (a pipe has no path at all): the
  // program's own standard output, written through the same stream as `-`.
  EXPECT_EQ(write_target("/dev/stdout").mode, WriteMode::standard_output);
  EXPECT_EQ(write_target("-").mode, WriteMode::standard_output);
}

TEST_F(WriteTargetTest, AnOwnDescriptorIsWrittenThroughItsOffset) {
  // A regular file open on descriptor N: what is written to /dev/fd/N lands after what the
  // descriptor wrote before, and what it writes after lands after that (one shared offset),
  // where a fresh open of the link would start again at the file's beginning.
  const fs::path file = dir_ / "shared.txt";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  const std::string link = "/dev/fd/" + std::to_string(fd);
  const WriteTarget target = write_target(link);
  EXPECT_EQ(target.mode, WriteMode::in_place);
  EXPECT_EQ(target.descriptor, fd);
  ASSERT_EQ(write_all(fd, "before\n"), 0);
  write_file_atomically(link, "through the link\n");
  ASSERT_EQ(write_all(fd, "after\n"), 0);
  ::close(fd);
  EXPECT_EQ(contents(file), "before\nthrough the link\nafter\n");
}

TEST_F(WriteTargetTest, ARunsFileThatIsASymlinkKeepsTheLink) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(dir_ / "kept-report.md") << "old report\n";
  fs::create_symlink(dir_ / "kept-report.md", out / "report.md");
  {
    OutputSet files(out);
    files.write("report.md", "new report\n");
    files.write("results.csv", "new csv\n");
    files.commit();
  }
  EXPECT_TRUE(fs::is_symlink(out / "report.md"));
  EXPECT_EQ(contents(dir_ / "kept-report.md"), "new report\n");
  EXPECT_EQ(contents(out / "results.csv"), "new csv\n");
}

}  // namespace
}  // namespace drivesweep
