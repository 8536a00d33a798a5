// OutputSet (src/report/output_set.cpp): a run's files replace the previous run's together, or
// not at all, and the manifest lets the next run remove what this one wrote and it does not.
// Each test works in a fresh folder holding an "earlier run" (written by hand, so without a
// manifest: a user's files as far as OutputSet knows) and reads the folder back from the file
// system.

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/report/atomic_file.hpp"
#include "drivesweep/report/output_set.hpp"

namespace drivesweep {
namespace {

namespace fs = std::filesystem;

// Every entry of a folder, hidden ones included: name -> contents ("/" for a folder).
std::map<std::string, std::string> listing(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_directory()) {
      out[e.path().filename().string()] = "/";
      continue;
    }
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    out[e.path().filename().string()] = text.str();
  }
  return out;
}

void write_plain(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// An output folder holding an earlier run's results.csv, results.json and an old plot.
class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("drivesweep_output_set_" + std::string(info->name()) + "_" +
                                        std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write_plain(dir_ / "results.csv", "old csv\n");
    write_plain(dir_ / "results.json", "old json\n");
    write_plain(dir_ / "speed_time.png", "old png\n");
    earlier_ = listing(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::map<std::string, std::string> earlier_;
};

TEST_F(OutputSetTest, CommitReplacesEveryFileAndLeavesNothingElse) {
  {
    OutputSet files(dir_);
    files.write("results.csv", "new csv\n");
    files.write("results.json", "new json\n");
    files.write("report.md", "new report\n");
    // Before the commit: the earlier run's files as they were, and the staging folder.
    std::map<std::string, std::string> staged = earlier_;
    staged[files.staging_folder().filename().string()] = "/";
    EXPECT_EQ(listing(dir_), staged);
    files.commit();
  }
  // speed_time.png is in no manifest: not a file drivesweep wrote, so it stays.
  const std::map<std::string, std::string> expected = {
      {"results.csv", "new csv\n"},
      {"results.json", "new json\n"},
      {"report.md", "new report\n"},
      {"speed_time.png", "old png\n"},
      {".drivesweep-files", "results.csv\nresults.json\nreport.md\n"}};
  EXPECT_EQ(listing(dir_), expected);
}

TEST_F(OutputSetTest, WithoutCommitTheEarlierRunIsLeftAsItWas) {
  {
    OutputSet files(dir_);
    files.write("results.csv", "new csv\n");
    files.write("report.md", "new report\n");
  }
  EXPECT_EQ(listing(dir_), earlier_);
}

TEST_F(OutputSetTest, AWriteThatFailsHalfWayLeavesTheEarlierRun) {
  // A file-size limit makes the second write fail (EFBIG) as a full disk would (ENOSPC).
  const std::string big(64 * 1024, 'x');
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  std::string error;
  {
    OutputSet files(dir_);
    rlimit small = saved;
    small.rlim_cur = 16 * 1024;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    try {
      files.write("results.csv", "new csv\n");
      files.write("results.json", big);
      files.write("report.md", "new report\n");
      files.commit();
    } catch (const OutputError& e) {
      error = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
  }
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error, (dir_ / "results.json").string() + ": cannot write: file too large");
  EXPECT_EQ(listing(dir_), earlier_);
}

TEST_F(OutputSetTest, AFileTheLastRunWroteAndThisOneDoesNotIsRemovedAndNothingElse) {
  {
    OutputSet first(dir_);  // a run with a Pareto front and plot data
    first.write("results.json", "first json\n");
    first.write("pareto.csv", "first pareto\n");
    first.write("plot-data.json", "first plot data\n");
    first.commit();
  }
  write_plain(dir_ / "notes.txt", "the user's own\n");
  {
    OutputSet second(dir_);  // one without
    second.write("results.json", "second json\n");
    second.write("report.md", "second report\n");
    second.commit();
  }
  // pareto.csv and plot-data.json were the first run's: gone. results.csv and speed_time.png
  // (the hand-written earlier run) and notes.txt are no run's: kept.
  const std::map<std::string, std::string> expected = {
      {"results.csv", "old csv\n"},      {"results.json", "second json\n"},
      {"report.md", "second report\n"},  {"speed_time.png", "old png\n"},
      {"notes.txt", "the user's own\n"}, {".drivesweep-files", "results.json\nreport.md\n"}};
  EXPECT_EQ(listing(dir_), expected);
}

TEST_F(OutputSetTest, AManifestNamesOnlyFilesOfItsFolder) {
  // A manifest edited by hand (or by anything else) cannot make a run remove a file elsewhere,
  // a folder, or itself.
  const fs::path outside = dir_.parent_path() / (dir_.filename().string() + "_outside.txt");
  write_plain(outside, "outside\n");
  fs::create_directory(dir_ / "a_folder");
  write_plain(dir_ / ".drivesweep-files", "../" + outside.filename().string() + "\n" +
                                              outside.string() + "\na_folder\n..\n" +
                                              ".drivesweep-files\n\nspeed_time.png\n");
  {
    OutputSet files(dir_);
    files.write("results.json", "new json\n");
    files.commit();
  }
  EXPECT_TRUE(fs::exists(outside));
  fs::remove(outside);
  const std::map<std::string, std::string> expected = {{"results.csv", "old csv\n"},
                                                       {"results.json", "new json\n"},
                                                       {"a_folder", "/"},
                                                       {".drivesweep-files", "results.json\n"}};
  EXPECT_EQ(listing(dir_), expected);  // speed_time.png, a plain name of the folder, went
}

TEST_F(OutputSetTest, KeepMovesWhatAnotherProgramWroteIntoTheStagingFolder) {
  {
    OutputSet files(dir_);
    write_plain(files.staging_folder() / "speed_time.png", "new png\n");
    files.keep("speed_time.png");
    try {
      files.keep("distance_time.png");
      ADD_FAILURE() << "keep() of a file nobody wrote did not throw";
    } catch (const OutputError& e) {
      EXPECT_EQ(std::string(e.what()), (dir_ / "distance_time.png").string() + ": not written");
    }
    files.commit();
  }
  std::map<std::string, std::string> expected = earlier_;
  expected["speed_time.png"] = "new png\n";
  expected[".drivesweep-files"] = "speed_time.png\n";
  EXPECT_EQ(listing(dir_), expected);
}

TEST_F(OutputSetTest, AFolderInTheWayFailsTheCommitBeforeAnythingMoves) {
  fs::create_directory(dir_ / "report.md");
  earlier_["report.md"] = "/";
  std::string error;
  {
    OutputSet files(dir_);
    files.write("results.csv", "new csv\n");
    files.write("report.md", "new report\n");
    try {
      files.commit();
    } catch (const InputError& e) {
      error = e.problems().front();
    }
  }
  EXPECT_EQ(error,
            (dir_ / "report.md").string() + ": is a folder, not a file; cannot write a file there");
  EXPECT_EQ(listing(dir_), earlier_);
}

TEST_F(OutputSetTest, AStagingFolderOfAProcessThatIsGoneIsRemoved) {
  // A child that has exited and been reaped: its pid names no process.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  const std::string gone = ".drivesweep-staging-" + std::to_string(child) + "-AbCdEf";
  const std::string alive = ".drivesweep-staging-" + std::to_string(::getpid()) + "-GhIjKl";
  const std::string other = ".drivesweep-staging-notapid";
  for (const std::string& folder : {gone, alive, other}) {
    fs::create_directory(dir_ / folder);
    write_plain(dir_ / folder / "results.json", "half\n");
  }
  { const OutputSet files(dir_); }
  std::map<std::string, std::string> expected = earlier_;
  expected[alive] = "/";  // a run still writing into this folder
  expected[other] = "/";  // not a name a run gives its folder
  EXPECT_EQ(listing(dir_), expected);
}

TEST_F(OutputSetTest, AnOutputFolderThatTakesNoFolderIsReported) {
  try {
    OutputSet files(dir_ / "missing");
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "missing").string() + ": cannot create a folder here: no such file");
  }
}

}  // namespace
}  // namespace drivesweep
