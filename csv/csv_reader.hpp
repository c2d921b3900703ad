#pragma once
// A CSV file read back: the header and every row as text cells, with numeric access by column
// name. Reads what CsvTable writes (RFC 4180 quoting) and the plain CSV of the simulation output.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dmls::csv {

class CsvFile {
 public:
  /// Throws std::runtime_error naming the file when it cannot be read or has no header.
  static CsvFile read(const std::filesystem::path& file);
  static CsvFile parse(const std::string& text, const std::string& source_name);

  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  bool has_column(const std::string& name) const { return index_of(name).has_value(); }

  const std::string& text(std::size_t row, const std::string& column) const;
  /// The cell as a number; NaN when it is empty or not a number.
  double number(std::size_t row, const std::string& column) const;
  std::vector<double> numbers(const std::string& column) const;

 private:
  std::optional<std::size_t> index_of(const std::string& name) const;
  std::size_t column(const std::string& name) const;

  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace dmls::csv
