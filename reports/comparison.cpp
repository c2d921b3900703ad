#include "comparison.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "reports/html_page.hpp"

namespace dmls::reports {

namespace {

/// Paragraphs are wrapped to this many characters: a terminal of 100 columns, the repo's width.
constexpr std::size_t kTextWidth = 100;

/// `text` broken at spaces into lines of at most kTextWidth characters (a longer word stands on
/// its own line), each line after the first starting with `indent`.
std::string wrapped(const std::string& text, const std::string& indent = "") {
  std::string out, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty()) continue;
    if (!line.empty() && display_width(line) + 1 + display_width(word) > kTextWidth) {
      out += line;
      out += '\n';
      line = indent;
    } else if (!line.empty()) {
      line += ' ';
    }
    line += word;
  }
  out += line;
  out += '\n';
  return out;
}

/// What the blocks of a section look like in a terminal.
struct TextBlock {
  std::string& out;
  void operator()(const ComparisonParagraph& p) const {
    out += '\n';
    out += wrapped(p.text);
  }
  void operator()(const ComparisonNotice& n) const {
    out += '\n';
    out += wrapped(fmt::format("note: {}", n.text), "      ");
  }
  void operator()(const ComparisonTable& t) const {
    out += "\n";
    if (!t.caption.empty()) out += t.caption + "\n";
    out += aligned_table(t.header, t.rows, t.alignment);
  }
  void operator()(const ComparisonStatements& s) const {
    for (const ComparisonStatements::Pair& pair : s.pairs) {
      out += fmt::format("\n{}\n", pair.label);
      out += "  ";
      out += wrapped(fmt::format("A: {}", pair.first), "     ");
      out += "  ";
      out += wrapped(fmt::format("B: {}", pair.second), "     ");
    }
  }
};

/// What the blocks of a section look like on the page.
struct HtmlBlock {
  HtmlPage& page;
  void operator()(const ComparisonParagraph& p) const { page.paragraph(p.text); }
  void operator()(const ComparisonNotice& n) const { page.notice(n.text); }
  void operator()(const ComparisonTable& t) const {
    if (!t.caption.empty()) page.heading(t.caption, 3);
    const bool texts = !t.alignment.empty() && t.alignment.size() >= t.header.size() &&
                       std::all_of(t.alignment.begin(), t.alignment.end(),
                                   [](ColumnAlignment a) { return a == ColumnAlignment::left; });
    page.table(t.header, t.rows, texts ? CellAlignment::texts : CellAlignment::numbers);
  }
  void operator()(const ComparisonStatements& s) const {
    std::vector<std::vector<std::string>> rows;
    for (const ComparisonStatements::Pair& pair : s.pairs) {
      rows.push_back({pair.label, pair.first, pair.second});
    }
    page.table({"", "A", "B"}, rows, CellAlignment::texts);
  }
};

}  // namespace

std::string comparison_text(const Comparison& comparison) {
  std::string out = comparison.title + "\n\n";
  for (const auto& [term, meaning] : comparison.legend) {
    out += wrapped(fmt::format("{}: {}", term, meaning), std::string(display_width(term) + 2, ' '));
  }
  for (const ComparisonSection& section : comparison.sections) {
    out +=
        fmt::format("\n\n{}\n{}\n", section.title, std::string(display_width(section.title), '='));
    for (const ComparisonBlock& block : section.blocks) std::visit(TextBlock{out}, block);
  }
  return out;
}

std::string comparison_html(const Comparison& comparison) {
  HtmlPage page(comparison.title);
  page.definitions(comparison.legend);
  for (const ComparisonSection& section : comparison.sections) {
    page.heading(section.title);
    for (const ComparisonBlock& block : section.blocks) std::visit(HtmlBlock{page}, block);
  }
  return page.html();
}

}  // namespace dmls::reports
