// report.md's Markdown as report.html's HTML: the expected HTML is written out by hand.

#include "drivesweep/report/html_markdown.hpp"

#include <gtest/gtest.h>

namespace drivesweep {
namespace {

TEST(HtmlMarkdown, EscapesTextForElementsAndAttributes) {
  EXPECT_EQ(html_escape("a < b & \"c\" > 'd'"), "a &lt; b &amp; &quot;c&quot; &gt; &#39;d&#39;");
}

TEST(HtmlMarkdown, SlugsAreLowerCaseWordsJoinedByHyphens) {
  EXPECT_EQ(html_slug("Ranked designs"), "ranked-designs");
  EXPECT_EQ(html_slug("Sensitivity to the assumptions"), "sensitivity-to-the-assumptions");
  EXPECT_EQ(html_slug("Rank 1: (the pick)!"), "rank-1-the-pick");
}

TEST(HtmlMarkdown, SectionsHeadingsParagraphsAndLists) {
  const std::string md =
      "# study\n\nSome **bold** and `code <x>`.\nSecond line.\n\n## Counts\n\n- one\n- two\n";
  EXPECT_EQ(markdown_to_html(md),
            "<h1>study</h1>\n"
            "<p>Some <strong>bold</strong> and <code>code &lt;x&gt;</code>. Second line.</p>\n"
            "<section id=\"counts\">\n<h2>Counts</h2>\n"
            "<ul>\n<li>one</li>\n<li>two</li>\n</ul>\n"
            "</section>\n");
}

TEST(HtmlMarkdown, TablesMarkTheirRightAlignedColumns) {
  const std::string md =
      "## Ranked designs\n\n| rank | motor | time s |\n| :--- | ---: | ---: |\n"
      "| 1 | A & B | 1.0144 |\n";
  EXPECT_EQ(markdown_to_html(md),
            "<section id=\"ranked-designs\">\n<h2>Ranked designs</h2>\n"
            "<div class=\"table-box\"><table class=\"data\">\n<thead><tr>"
            "<th scope=\"col\">rank</th><th scope=\"col\" class=\"num\">motor</th>"
            "<th scope=\"col\" class=\"num\">time s</th></tr></thead>\n<tbody>\n"
            "<tr><td>1</td><td class=\"num\">A &amp; B</td><td class=\"num\">1.0144</td></tr>\n"
            "</tbody>\n</table></div>\n</section>\n");
}

TEST(HtmlMarkdown, FooterRowsGoUnderTheFirstTableOfTheirSection) {
  const std::string md =
      "## Other\n\n| a |\n| :--- |\n| 1 |\n\n## Ranked designs\n\n| a |\n| :--- |\n| 2 |\n\n"
      "| b |\n| :--- |\n| 3 |\n";
  const std::string html = markdown_to_html(md, {{"Ranked designs", "baseline", {{"<base>"}}}});
  const std::string footer =
      "<tfoot>\n<tr class=\"baseline\"><td>&lt;base&gt;</td></tr>\n</tfoot>\n";
  ASSERT_NE(html.find(footer), std::string::npos) << html;
  EXPECT_EQ(html.find(footer), html.rfind(footer));  // once
  EXPECT_LT(html.find("<td>2</td>"), html.find(footer));
  EXPECT_GT(html.find("<td>3</td>"), html.find(footer));
}

TEST(HtmlMarkdown, LinksAndImagesKeepTheirTextOnly) {
  EXPECT_EQ(markdown_to_html("See [the docs](docs/x.md) and ![a plot](p.png), [0, 1] stays.\n"),
            "<p>See the docs and a plot, [0, 1] stays.</p>\n");
}

// A line that starts with '#' but is no heading is a paragraph (it once looped for ever).
TEST(HtmlMarkdown, HashLinesThatAreNoHeadingAreParagraphs) {
  EXPECT_EQ(markdown_to_html("#1 is the pick\n#### deep\n"), "<p>#1 is the pick #### deep</p>\n");
}

}  // namespace
}  // namespace drivesweep
