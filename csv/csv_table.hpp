#pragma once
// A table written as CSV: a header row and rows of cells, numbers at full precision.
//
// Every table the program writes (design, results, time series) goes through this writer so that
// the files read back exactly: numbers round-trip (17 significant digits), texts containing commas,
// quotes or line breaks are quoted as RFC 4180 says.

#include <filesystem>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

namespace dmls::csv {

using CsvCell = std::variant<double, long long, std::string>;

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header);

  /// Throws std::invalid_argument when the row's length differs from the header's.
  void add_row(std::vector<CsvCell> row);

  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }

  void write(std::ostream& out) const;
  /// Writes to `file` through a temporary file renamed into place, so a reader never sees half a
  /// table. Throws std::runtime_error when the file cannot be written.
  void write(const std::filesystem::path& file) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<CsvCell>> rows_;
};

/// A cell as CSV text.
std::string csv_cell_text(const CsvCell& cell);

}  // namespace dmls::csv
