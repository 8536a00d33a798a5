#include "drivesweep/study/output_folder.hpp"

#include <gtest/gtest.h>

#include <string>

namespace drivesweep {
namespace {

TEST(OutputFolder, ANameThatIsAlreadySafeIsKept) {
  EXPECT_EQ(output_folder_name("shear-force-sweep", "x"), "shear-force-sweep");
  EXPECT_EQ(output_folder_name("kestrel_v2.1", "x"), "kestrel_v2.1");
}

TEST(OutputFolder, NoNameLeavesTheWorkingFolder) {
  EXPECT_EQ(output_folder_name("../escaped", "x"), "escaped");
  EXPECT_EQ(output_folder_name("/tmp/escaped", "x"), "tmp-escaped");
  EXPECT_EQ(output_folder_name("a/../../b", "x"), "a-..-..-b");  // one folder, no separator
  EXPECT_EQ(output_folder_name("C:\\robots\\kestrel", "x"), "C-robots-kestrel");
}

TEST(OutputFolder, OtherCharactersBecomeOneDash) {
  EXPECT_EQ(output_folder_name("Kestrel v2 (final)", "x"), "Kestrel-v2-final");
  EXPECT_EQ(output_folder_name("tab\there\nnewline", "x"), "tab-here-newline");
  EXPECT_EQ(output_folder_name("Zürich 30 lb", "x"), "Zürich-30-lb");  // non-ASCII kept
}

TEST(OutputFolder, NeverHiddenNeverDotOrDotDot) {
  EXPECT_EQ(output_folder_name(".hidden", "x"), "hidden");
  EXPECT_EQ(output_folder_name("trailing...", "x"), "trailing");
  EXPECT_EQ(output_folder_name("..", "stem"), "stem");
  EXPECT_EQ(output_folder_name(".", "stem"), "stem");
}

TEST(OutputFolder, ANameThatGivesNothingFallsBackToTheFileThenAFixedName) {
  EXPECT_EQ(output_folder_name("", "my-study"), "my-study");
  EXPECT_EQ(output_folder_name("\t", "my-study"), "my-study");
  EXPECT_EQ(output_folder_name("///", "..."), "drivesweep-results");
}

TEST(OutputFolder, ALongNameIsCutAtACharacterBoundary) {
  EXPECT_EQ(output_folder_name(std::string(300, 'x'), "s"), std::string(100, 'x'));
  // 99 bytes, then a two-byte character that would end at byte 101: cut before it.
  EXPECT_EQ(output_folder_name(std::string(99, 'a') + "\xC3\xBC" + "b", "s"), std::string(99, 'a'));
  // A cut that leaves a trailing '-' drops it.
  EXPECT_EQ(output_folder_name(std::string(99, 'a') + " b", "s"), std::string(99, 'a'));
}

TEST(OutputFolder, SafeFolderNameIsEmptyWhenNothingIsLeft) {
  EXPECT_EQ(safe_folder_name("."), "");
  EXPECT_EQ(safe_folder_name(" / "), "");
  EXPECT_EQ(safe_folder_name("ok"), "ok");
}

}  // namespace
}  // namespace drivesweep
