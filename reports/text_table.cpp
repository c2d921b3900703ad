#include "text_table.hpp"

#include <algorithm>

namespace dmls::reports {

std::size_t display_width(const std::string& text) {
  // A UTF-8 continuation byte is 10xxxxxx; every other byte begins a character.
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

std::string aligned_table(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows,
                          const std::vector<ColumnAlignment>& alignment) {
  std::vector<std::size_t> widths(header.size(), 0);
  for (std::size_t c = 0; c < header.size(); ++c) widths[c] = display_width(header[c]);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < std::min(row.size(), widths.size()); ++c) {
      widths[c] = std::max(widths[c], display_width(row[c]));
    }
  }
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < widths.size(); ++c) {
      const std::string cell = c < cells.size() ? cells[c] : std::string();
      const std::string padding(widths[c] - display_width(cell), ' ');
      const bool left = c < alignment.size() && alignment[c] == ColumnAlignment::left;
      if (c > 0) text += "  ";
      text += left ? cell + padding : padding + cell;
    }
    // Trailing blanks of a left-aligned last column would only wrap narrow terminals.
    text.erase(text.find_last_not_of(' ') + 1);
    return text + '\n';
  };
  std::string text = line(header);
  std::vector<std::string> rules;
  for (const std::size_t w : widths) rules.emplace_back(w, '-');
  text += line(rules);
  for (const auto& row : rows) text += line(row);
  return text;
}

}  // namespace dmls::reports
