#pragma once
// A small table of strings rendered as aligned console text or as a Markdown table.

#include <string>
#include <vector>

namespace drivesweep {

struct TextTable {
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
  bool all_left = false;  // every column left-aligned (words), not only the first (numbers)

  [[nodiscard]] std::string to_console() const;   // first column left, the rest right-aligned
  [[nodiscard]] std::string to_markdown() const;  // GitHub-flavoured pipe table
};

}  // namespace drivesweep
