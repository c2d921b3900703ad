#pragma once
// `dmls-study compare`'s document: two output directories side by side in titled sections of
// paragraphs, notices, tables and paired statements, written once and shown two ways — as aligned
// text for a terminal and as an HTML page in the report's style (html_page.hpp).

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "reports/text_table.hpp"

namespace dmls::reports {

struct ComparisonParagraph {
  std::string text;
};

/// Text that stands out: what could not be compared and why, a difference that matters.
struct ComparisonNotice {
  std::string text;
};

struct ComparisonTable {
  std::string caption;  ///< "" for none
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<ColumnAlignment> alignment;  ///< per column; right beyond it
};

/// Statements too long for a table cell in a terminal, each with what either side says:
/// "verification", "A: point 21, mean of 3 replicate beds ...", "B: ...".
struct ComparisonStatements {
  struct Pair {
    std::string label;
    std::string first;
    std::string second;
  };
  std::vector<Pair> pairs;
};

using ComparisonBlock =
    std::variant<ComparisonParagraph, ComparisonNotice, ComparisonTable, ComparisonStatements>;

struct ComparisonSection {
  std::string title;
  std::vector<ComparisonBlock> blocks;
};

struct Comparison {
  std::string title;
  /// What "A" and "B" stand for: the directories and what they hold.
  std::vector<std::pair<std::string, std::string>> legend;
  std::vector<ComparisonSection> sections;
};

/// The comparison as text for a terminal: the legend, then each section's title underlined and
/// its blocks, tables aligned, paired statements on indented "A:" and "B:" lines.
std::string comparison_text(const Comparison& comparison);

/// The comparison as a self-contained HTML page (HtmlPage): paired statements as a table.
std::string comparison_html(const Comparison& comparison);

}  // namespace dmls::reports
