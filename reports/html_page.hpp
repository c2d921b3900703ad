#pragma once
// One self-contained HTML page: inline CSS, images embedded as data: URIs, no scripts and no
// external references, so report.html works offline, mailed or archived on its own. Text is
// escaped; the page is built in order, section by section.

#include <filesystem>
#include <string>
#include <vector>

namespace dmls::reports {

/// How the cells of a table line up: numbers on the right (all but the first column), or texts
/// (values as written, sentences) on the left.
enum class CellAlignment { numbers, texts };

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);

  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);
  /// A paragraph that stands out: a missing input, a skipped plot, a warning.
  void notice(const std::string& text);
  void bullet_list(const std::vector<std::string>& items);
  void definitions(const std::vector<std::pair<std::string, std::string>>& terms);
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows,
             CellAlignment alignment = CellAlignment::numbers);
  void preformatted(const std::string& text);
  /// Embeds the PNG file as a data: URI; throws std::runtime_error when it cannot be read.
  void figure(const std::filesystem::path& png, const std::string& caption);

  std::string html() const;

 private:
  std::string title_;
  std::string body_;
};

/// `text` with &, <, >, " escaped for HTML.
std::string html_escaped(const std::string& text);

}  // namespace dmls::reports
