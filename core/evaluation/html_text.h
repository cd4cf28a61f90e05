#pragma once
// The few pieces of HTML the printable reports are made of: escaping, a table, the page
// with its inline, print-friendly style sheet. Self-contained pages only (no external files,
// fonts or scripts): a clinic prints the page and files it.
#include <string>
#include <string_view>
#include <vector>

namespace uscal {

// &, <, >, " and ' escaped: any text from a file or a user goes through this.
std::string HtmlEscape(std::string_view text);

// printf into a std::string (reports format many numbers).
std::string FormatText(const char* format, ...) __attribute__((format(printf, 1, 2)));

// A table with a header row; cells are HTML already (escape text with HtmlEscape).
class HtmlTable {
 public:
  explicit HtmlTable(std::vector<std::string> header, std::string css_class = "");
  HtmlTable& AddRow(std::vector<std::string> cells);
  std::string Render() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::string css_class_;
};

// <section> with an <h2> title (escaped) and HTML content; kept on one printed page.
std::string HtmlSection(const std::string& title, const std::string& content);

// The whole document: title (escaped) in <title> and <h1>, the style sheet, the body.
std::string HtmlPage(const std::string& title, const std::string& body);

// "2024-05-01 14:03" in local time, for the report's date line.
std::string CurrentDateText();

}  // namespace uscal
