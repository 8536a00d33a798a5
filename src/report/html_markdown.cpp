#include "drivesweep/report/html_markdown.hpp"

#include <cctype>
#include <sstream>

namespace drivesweep {
namespace {

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

// The spans report.md uses inside a line: `code`, **bold**, [text](link) (the text alone; an
// image ![alt](file) its alt text).
std::string inline_html(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == '`') {
      const std::size_t end = s.find('`', i + 1);
      if (end != std::string_view::npos) {
        out += "<code>" + html_escape(s.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    }
    if (starts_with(s.substr(i), "**")) {
      const std::size_t end = s.find("**", i + 2);
      if (end != std::string_view::npos) {
        out += "<strong>" + inline_html(s.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
        continue;
      }
    }
    if (s[i] == '[' || starts_with(s.substr(i), "![")) {
      const std::size_t open = s[i] == '!' ? i + 1 : i;
      const std::size_t close = s.find(']', open);
      const bool link =
          close != std::string_view::npos && close + 1 < s.size() && s[close + 1] == '(';
      const std::size_t end = link ? s.find(')', close) : std::string_view::npos;
      if (end != std::string_view::npos) {
        out += inline_html(s.substr(open + 1, close - open - 1));
        i = end + 1;
        continue;
      }
    }
    out += html_escape(s.substr(i, 1));
    ++i;
  }
  return out;
}

// "| a | b |" -> {"a", "b"}.
std::vector<std::string> table_cells(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t start = line.find('|') + 1;
  for (std::size_t bar = line.find('|', start); bar != std::string_view::npos;
       bar = line.find('|', start)) {
    std::string_view cell = line.substr(start, bar - start);
    while (!cell.empty() && cell.front() == ' ') cell.remove_prefix(1);
    while (!cell.empty() && cell.back() == ' ') cell.remove_suffix(1);
    cells.emplace_back(cell);
    start = bar + 1;
  }
  return cells;
}

class MarkdownConverter {
 public:
  explicit MarkdownConverter(const std::vector<HtmlTableFooter>& footers) : footers_(footers) {}

  std::string convert(std::string_view markdown) {
    std::vector<std::string_view> lines;
    for (std::size_t start = 0; start < markdown.size();) {
      std::size_t end = markdown.find('\n', start);
      if (end == std::string_view::npos) end = markdown.size();
      lines.push_back(markdown.substr(start, end - start));
      start = end + 1;
    }
    for (std::size_t i = 0; i < lines.size();) i = block(lines, i);
    close_section();
    return out_.str();
  }

 private:
  // Converts the block starting at lines[i]; returns the index after it.
  std::size_t block(const std::vector<std::string_view>& lines, std::size_t i) {
    const std::string_view line = lines[i];
    if (line.empty()) return i + 1;
    if (starts_with(line, "## ")) {
      open_section(line.substr(3));
      return i + 1;
    }
    if (starts_with(line, "# ") || starts_with(line, "### ")) {
      const bool top = line[1] == ' ';
      const char* tag = top ? "h1" : "h3";
      out_ << "<" << tag << ">" << inline_html(line.substr(top ? 2 : 4)) << "</" << tag << ">\n";
      return i + 1;
    }
    std::size_t end = i;
    auto run_of = [&](auto&& is_member) {
      while (end < lines.size() && !lines[end].empty() && is_member(lines[end])) ++end;
    };
    if (starts_with(line, "|")) {
      run_of([](std::string_view l) { return starts_with(l, "|"); });
      table(lines, i, end);
    } else if (starts_with(line, "- ")) {
      run_of([](std::string_view l) { return starts_with(l, "- "); });
      out_ << "<ul>\n";
      for (std::size_t k = i; k < end; ++k)
        out_ << "<li>" << inline_html(lines[k].substr(2)) << "</li>\n";
      out_ << "</ul>\n";
    } else {
      ++end;  // a paragraph is at least its first line
      run_of([](std::string_view l) {
        return !starts_with(l, "|") && !starts_with(l, "- ") && !starts_with(l, "# ") &&
               !starts_with(l, "## ") && !starts_with(l, "### ");
      });
      out_ << "<p>";
      for (std::size_t k = i; k < end; ++k) out_ << (k > i ? " " : "") << inline_html(lines[k]);
      out_ << "</p>\n";
    }
    return end;
  }

  void open_section(std::string_view heading) {
    close_section();
    section_ = std::string(heading);
    tables_in_section_ = 0;
    out_ << "<section id=\"" << html_slug(heading) << "\">\n<h2>" << inline_html(heading)
         << "</h2>\n";
  }
  void close_section() {
    if (!section_.empty()) out_ << "</section>\n";
    section_.clear();
  }

  // A header line, the alignment line, then the rows.
  void table(const std::vector<std::string_view>& lines, std::size_t begin, std::size_t end) {
    const std::vector<std::string> headers = table_cells(lines[begin]);
    std::vector<bool> numeric;
    if (begin + 1 < end) {
      for (const std::string& a : table_cells(lines[begin + 1])) numeric.push_back(a == "---:");
    }
    auto cell_class = [&](std::size_t c) {
      return c < numeric.size() && numeric[c] ? std::string(" class=\"num\"") : std::string();
    };
    out_ << "<div class=\"table-box\"><table class=\"data\">\n<thead><tr>";
    for (std::size_t c = 0; c < headers.size(); ++c) {
      out_ << "<th scope=\"col\"" << cell_class(c) << ">" << inline_html(headers[c]) << "</th>";
    }
    out_ << "</tr></thead>\n<tbody>\n";
    for (std::size_t k = begin + 2; k < end; ++k) {
      const std::vector<std::string> cells = table_cells(lines[k]);
      out_ << "<tr>";
      for (std::size_t c = 0; c < cells.size(); ++c) {
        out_ << "<td" << cell_class(c) << ">" << inline_html(cells[c]) << "</td>";
      }
      out_ << "</tr>\n";
    }
    out_ << "</tbody>\n";
    if (tables_in_section_++ == 0) footer(cell_class);
    out_ << "</table></div>\n";
  }

  template <typename CellClass>
  void footer(const CellClass& cell_class) {
    for (const HtmlTableFooter& f : footers_) {
      if (f.section != section_ || f.rows.empty()) continue;
      out_ << "<tfoot>\n";
      for (const std::vector<std::string>& row : f.rows) {
        out_ << "<tr class=\"" << html_escape(f.row_class) << "\">";
        for (std::size_t c = 0; c < row.size(); ++c) {
          out_ << "<td" << cell_class(c) << ">" << html_escape(row[c]) << "</td>";
        }
        out_ << "</tr>\n";
      }
      out_ << "</tfoot>\n";
    }
  }

  const std::vector<HtmlTableFooter>& footers_;
  std::ostringstream out_;
  std::string section_;
  std::size_t tables_in_section_ = 0;
};

}  // namespace

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string html_slug(std::string_view heading) {
  std::string out;
  for (const char c : heading) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) != 0) {
      out += static_cast<char>(std::tolower(u));
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

std::string markdown_to_html(std::string_view markdown,
                             const std::vector<HtmlTableFooter>& footers) {
  return MarkdownConverter(footers).convert(markdown);
}

}  // namespace drivesweep
