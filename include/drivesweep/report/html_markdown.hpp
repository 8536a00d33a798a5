#pragma once
// report.md's Markdown as HTML, for report.html: the subset report_markdown writes (headings,
// paragraphs, "- " lists, pipe tables, **bold**, `code`, [text](link) written as its text
// alone, so that the page refers to nothing outside itself). Each "## " section is a <section>
// whose id is its heading made a slug ("Ranked designs" -> "ranked-designs"); every table is a
// plain <table class="data">, its right-aligned columns marked class="num".

#include <string>
#include <string_view>
#include <vector>

namespace drivesweep {

// Text made safe inside HTML elements and attribute values.
[[nodiscard]] std::string html_escape(std::string_view text);
// "Ranked designs" -> "ranked-designs": lower-case letters and digits, runs of others one '-'.
[[nodiscard]] std::string html_slug(std::string_view heading);

// Rows added to the first table of a section, in a <tfoot> whose rows have class `row_class`
// (cells as plain text).
struct HtmlTableFooter {
  std::string section;  // the "## " heading's text
  std::string row_class;
  std::vector<std::vector<std::string>> rows;
};

[[nodiscard]] std::string markdown_to_html(std::string_view markdown,
                                           const std::vector<HtmlTableFooter>& footers = {});

}  // namespace drivesweep
