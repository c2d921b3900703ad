#pragma once
// A table as a terminal shows it: columns padded to their widest cell and two spaces apart, the
// header underlined. Widths count characters, not bytes, so that "±", "²" and "–" line up.

#include <string>
#include <vector>

namespace dmls::reports {

/// How the cells of a column line up: texts on the left, numbers on the right (as report.html).
enum class ColumnAlignment { left, right };

/// The table as lines of text, each ending in a newline. `alignment` has one entry per column;
/// columns beyond it are right-aligned. Rows shorter than the header are padded with blanks.
std::string aligned_table(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows,
                          const std::vector<ColumnAlignment>& alignment);

/// The characters of UTF-8 `text` (the bytes that begin one): its width in a terminal for the
/// Latin, Greek and symbol characters the reports write.
std::size_t display_width(const std::string& text);

}  // namespace dmls::reports
