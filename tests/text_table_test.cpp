// Tests of TextTable (src/report/text_table.cpp): the console and Markdown text of small tables,
// each expected text written out here character by character.

#include "drivesweep/report/text_table.hpp"

#include <gtest/gtest.h>

#include <string>

namespace drivesweep {
namespace {

// Widths: the first column is 9 wide ("long name"), the second 3 ("333"), the third 3 ("bcd").
TextTable three_columns() {
  return {{"name", "a", "bcd"}, {{"x", "1", "22"}, {"long name", "333", "4"}}};
}

TEST(TextTable, ConsoleAlignsNamesLeftAndNumbersRight) {
  // 9 + 2 + 3 + 2 + 3 = 19 characters a line, the rule as long.
  const std::string want =
      "name         a  bcd\n"
      "-------------------\n"
      "x            1   22\n"
      "long name  333    4\n";
  EXPECT_EQ(three_columns().to_console(), want);
}

TEST(TextTable, ConsoleFillsMissingCellsAndIgnoresCellsBeyondTheHeaders) {
  const TextTable t{{"k", "value"}, {{"short"}, {"a", "1", "extra"}}};
  const std::string want =
      "k      value\n"
      "------------\n"
      "short       \n"
      "a          1\n";
  EXPECT_EQ(t.to_console(), want);
}

TEST(TextTable, ConsoleOfHeadersAloneIsTheHeaderAndItsRule) {
  const TextTable t{{"rank", "time s"}, {}};
  EXPECT_EQ(t.to_console(), "rank  time s\n------------\n");
}

TEST(TextTable, MarkdownIsAPipeTableWithTheFirstColumnLeftAligned) {
  const std::string want =
      "| name | a | bcd |\n"
      "| :--- | ---: | ---: |\n"
      "| x | 1 | 22 |\n"
      "| long name | 333 | 4 |\n";
  EXPECT_EQ(three_columns().to_markdown(), want);
}

TEST(TextTable, MarkdownWritesEachRowsOwnCells) {
  const TextTable t{{"k", "value"}, {{"only"}}};
  EXPECT_EQ(t.to_markdown(), "| k | value |\n| :--- | ---: |\n| only |\n");
}

}  // namespace
}  // namespace drivesweep
