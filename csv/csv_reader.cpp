#include "csv_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "csv/text_file.hpp"

namespace dmls::csv {

namespace {

/// Splits RFC 4180 text into records of fields; quoted fields may hold commas, quotes, newlines.
std::vector<std::vector<std::string>> records_of(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false;
  bool pending = false;  // a record has begun
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    pending = true;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(record));
      record.clear();
      pending = false;
    } else {
      field += c;
    }
  }
  if (pending) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace

CsvFile CsvFile::read(const std::filesystem::path& file) {
  return parse(read_text(file), file.string());
}

CsvFile CsvFile::parse(const std::string& text, const std::string& source_name) {
  std::vector<std::vector<std::string>> records = records_of(text);
  if (records.empty()) throw std::runtime_error(fmt::format("{}: no header row", source_name));
  CsvFile csv;
  csv.source_ = source_name;
  csv.header_ = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != csv.header_.size()) {
      throw std::runtime_error(fmt::format("{}: row {} has {} cells, the header {}", source_name,
                                           r + 1, records[r].size(), csv.header_.size()));
    }
    csv.rows_.push_back(std::move(records[r]));
  }
  return csv;
}

std::optional<std::size_t> CsvFile::index_of(const std::string& name) const {
  for (std::size_t j = 0; j < header_.size(); ++j) {
    if (header_[j] == name) return j;
  }
  return std::nullopt;
}

std::size_t CsvFile::column(const std::string& name) const {
  const auto found = index_of(name);
  if (!found) throw std::runtime_error(fmt::format("{}: no column '{}'", source_, name));
  return *found;
}

const std::string& CsvFile::text(std::size_t row, const std::string& name) const {
  return rows_.at(row)[column(name)];
}

double CsvFile::number(std::size_t row, const std::string& name) const {
  const std::string& cell = text(row, name);
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  return !cell.empty() && *end == '\0' ? value : std::nan("");
}

std::vector<double> CsvFile::numbers(const std::string& name) const {
  std::vector<double> values;
  values.reserve(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) values.push_back(number(r, name));
  return values;
}

}  // namespace dmls::csv
