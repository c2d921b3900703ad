#include "html_page.hpp"

#include <fmt/format.h>

#include "csv/text_file.hpp"
#include "reports/base64.hpp"

namespace dmls::reports {

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em;
       color: #1d1d1d; line-height: 1.4; }
h1 { border-bottom: 2px solid #444; padding-bottom: 0.2em; }
h2 { border-bottom: 1px solid #bbb; margin-top: 2em; }
.wide { overflow-x: auto; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }
th { background: #eee; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0 2em; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
.notice { background: #fff4d6; border-left: 4px solid #e0a800; padding: 0.4em 0.8em; }
table.terms th { text-align: left; }
table.terms td { text-align: left; }
table.texts th, table.texts td { text-align: left; vertical-align: top; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
)";

}  // namespace

std::string html_escaped(const std::string& text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

void HtmlPage::heading(const std::string& text, int level) {
  body_ += fmt::format("<h{0}>{1}</h{0}>\n", level, html_escaped(text));
}

void HtmlPage::paragraph(const std::string& text) {
  body_ += fmt::format("<p>{}</p>\n", html_escaped(text));
}

void HtmlPage::notice(const std::string& text) {
  body_ += fmt::format("<p class=\"notice\">{}</p>\n", html_escaped(text));
}

void HtmlPage::bullet_list(const std::vector<std::string>& items) {
  body_ += "<ul>\n";
  for (const std::string& item : items) body_ += fmt::format("<li>{}</li>\n", html_escaped(item));
  body_ += "</ul>\n";
}

void HtmlPage::definitions(const std::vector<std::pair<std::string, std::string>>& terms) {
  body_ += "<table class=\"terms\">\n";
  for (const auto& [term, value] : terms) {
    body_ +=
        fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", html_escaped(term), html_escaped(value));
  }
  body_ += "</table>\n";
}

void HtmlPage::table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows, CellAlignment alignment) {
  // Wide tables (a results table with every response) scroll instead of leaving the page.
  body_ += alignment == CellAlignment::texts ? "<div class=\"wide\"><table class=\"texts\">\n<tr>"
                                             : "<div class=\"wide\"><table>\n<tr>";
  for (const std::string& h : header) body_ += fmt::format("<th>{}</th>", html_escaped(h));
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += fmt::format("<td>{}</td>", html_escaped(cell));
    body_ += "</tr>\n";
  }
  body_ += "</table></div>\n";
}

void HtmlPage::preformatted(const std::string& text) {
  body_ += fmt::format("<pre>{}</pre>\n", html_escaped(text));
}

void HtmlPage::figure(const std::filesystem::path& png, const std::string& caption) {
  const std::string bytes = csv::read_text(png);
  const std::string data =
      base64_encode({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
  body_ += fmt::format(
      "<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\">"
      "<figcaption>{0}</figcaption></figure>\n",
      html_escaped(caption), data);
}

std::string HtmlPage::html() const {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n"
      "<style>{1}</style>\n</head>\n<body>\n<h1>{0}</h1>\n{2}</body>\n</html>\n",
      html_escaped(title_), kStyle, body_);
}

}  // namespace dmls::reports
