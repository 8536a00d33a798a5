#include "drivesweep/report/text_table.hpp"

#include <algorithm>

namespace drivesweep {

std::string TextTable::to_console() const {
  std::vector<std::size_t> width(headers.size());
  for (std::size_t c = 0; c < headers.size(); ++c) width[c] = headers[c].size();
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) {
      width[c] = std::max(width[c], row[c].size());
    }
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t c = 0; c < width.size(); ++c) {
      const std::string& cell = c < cells.size() ? cells[c] : std::string();
      const std::string pad(width[c] - cell.size(), ' ');
      if (c == 0 || all_left) {
        out += (c == 0 ? "" : "  ") + cell + pad;
      } else {
        out += "  " + pad + cell;  // names left, numbers right
      }
    }
    if (all_left) out.erase(out.find_last_not_of(' ') + 1);  // the last column's padding
    return out + "\n";
  };
  std::string out = line(headers);
  std::size_t total = 0;
  for (std::size_t w : width) total += w;
  out += std::string(total + 2 * (width.empty() ? 0 : width.size() - 1), '-') + "\n";
  for (const auto& row : rows) out += line(row);
  return out;
}

std::string TextTable::to_markdown() const {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (const auto& cell : cells) out += " " + cell + " |";
    return out + "\n";
  };
  std::string out = line(headers) + "|";
  for (std::size_t c = 0; c < headers.size(); ++c) {
    out += c == 0 || all_left ? " :--- |" : " ---: |";
  }
  out += "\n";
  for (const auto& row : rows) out += line(row);
  return out;
}

}  // namespace drivesweep
