#include "csv_table.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace dmls::csv {

namespace {

std::string quoted_if_needed(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

template <typename Cells>
void write_line(std::ostream& out, const Cells& cells) {
  bool first = true;
  for (const auto& cell : cells) {
    if (!first) out << ',';
    out << csv_cell_text(cell);
    first = false;
  }
  out << '\n';
}

}  // namespace

std::string csv_cell_text(const CsvCell& cell) {
  if (const double* number = std::get_if<double>(&cell)) return fmt::format("{:.17g}", *number);
  if (const long long* integer = std::get_if<long long>(&cell)) return fmt::format("{}", *integer);
  return quoted_if_needed(std::get<std::string>(cell));
}

CsvTable::CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

void CsvTable::add_row(std::vector<CsvCell> row) {
  if (row.size() != header_.size()) {
    throw std::invalid_argument(
        fmt::format("CSV row has {} cells, the header {}", row.size(), header_.size()));
  }
  rows_.push_back(std::move(row));
}

void CsvTable::write(std::ostream& out) const {
  std::vector<CsvCell> header_cells(header_.begin(), header_.end());
  write_line(out, header_cells);
  for (const auto& row : rows_) write_line(out, row);
}

void CsvTable::write(const std::filesystem::path& file) const {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    write(out);
    // Closed before it is judged: what the buffer still holds is written (or fails, on a full
    // disk) only then.
    out.close();
    if (!out) {
      throw std::runtime_error(
          fmt::format("cannot write {}: {}", temporary.string(), std::strerror(errno)));
    }
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace dmls::csv
