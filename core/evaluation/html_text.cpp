#include "core/evaluation/html_text.h"

#include <cstdarg>
#include <cstdio>
#include <ctime>

namespace uscal {

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string FormatText(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int size = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string text(size > 0 ? static_cast<size_t>(size) : 0, '\0');
  if (size > 0) std::vsnprintf(text.data(), text.size() + 1, format, args);
  va_end(args);
  return text;
}

HtmlTable::HtmlTable(std::vector<std::string> header, std::string css_class)
    : header_(std::move(header)), css_class_(std::move(css_class)) {}

HtmlTable& HtmlTable::AddRow(std::vector<std::string> cells) {
  rows_.push_back(std::move(cells));
  return *this;
}

std::string HtmlTable::Render() const {
  std::string html = css_class_.empty() ? "<table>" : "<table class=\"" + css_class_ + "\">";
  html += "<thead><tr>";
  for (const std::string& h : header_) html += "<th>" + h + "</th>";
  html += "</tr></thead><tbody>";
  for (const std::vector<std::string>& row : rows_) {
    html += "<tr>";
    for (const std::string& cell : row) html += "<td>" + cell + "</td>";
    html += "</tr>";
  }
  return html + "</tbody></table>\n";
}

std::string HtmlSection(const std::string& title, const std::string& content) {
  return "<section><h2>" + HtmlEscape(title) + "</h2>\n" + content + "</section>\n";
}

namespace {

// Print first: black on white, A4 margins, sections and figures never split across pages.
constexpr const char* kStyle = R"(
@page { size: A4; margin: 14mm; }
body { font-family: "DejaVu Sans", Arial, Helvetica, sans-serif; font-size: 10.5pt;
       color: #111; background: #fff; max-width: 190mm; margin: 0 auto; padding: 6mm; }
h1 { font-size: 17pt; margin: 0 0 2mm 0; }
h2 { font-size: 12.5pt; border-bottom: 1px solid #555; margin: 5mm 0 2mm 0; padding-bottom: 1mm; }
h3 { font-size: 11pt; margin: 3mm 0 1mm 0; }
section { break-inside: avoid; page-break-inside: avoid; }
table { border-collapse: collapse; margin: 1mm 0 2mm 0; }
th, td { border: 1px solid #999; padding: 1mm 2.2mm; text-align: right; vertical-align: top; }
th { background: #eee; }
td:first-child, th:first-child { text-align: left; }
table.matrix td { font-family: "DejaVu Sans Mono", monospace; border: none; padding: 0.3mm 2mm; }
table.matrix td.bar { border-left: 1px solid #333; }
.meta td { border: none; text-align: left; padding: 0.4mm 3mm 0.4mm 0; }
.note { color: #444; font-size: 9pt; }
.warnings { border: 2px solid #b03a2e; padding: 1.5mm 3mm; margin: 2mm 0; }
.ok { border: 1px solid #2e7d32; padding: 1.5mm 3mm; margin: 2mm 0; }
figure { margin: 2mm 0; break-inside: avoid; page-break-inside: avoid; }
figcaption { font-size: 9pt; color: #333; }
svg text { font-family: "DejaVu Sans", Arial, sans-serif; }
.signature td { border: none; padding: 5mm 8mm 0 0; text-align: left; }
@media print { body { padding: 0; } a { color: #111; text-decoration: none; } }
)";

}  // namespace

std::string HtmlPage(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         HtmlEscape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" +
         HtmlEscape(title) + "</h1>\n" + body + "</body>\n</html>\n";
}

std::string CurrentDateText() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M", &local);
  return buffer;
}

}  // namespace uscal
