#include "display_tables.hpp"

#include <cmath>
#include <filesystem>

#include "csv/csv_table.hpp"
#include "reports/analysis_files.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;

std::optional<DisplayUnit> column_unit(const CampaignFiles& files, const std::string& column) {
  for (std::size_t j = 0; j < files.factors.size(); ++j) {
    if (files.factors[j].key == column) return files.factor_unit(j);
  }
  for (std::size_t k = 0; k < files.responses.size(); ++k) {
    const std::string& name = files.responses[k];
    if (column == name) return files.response_unit(k);
    for (const char* statistic : {"_mean", "_sd", "_se"}) {
      if (column == name + statistic) return files.response_unit(k);
    }
  }
  return std::nullopt;
}

std::vector<std::vector<std::string>> display_rows(const CampaignFiles& files,
                                                   const csv::CsvFile& table,
                                                   const std::vector<std::string>& columns) {
  std::vector<std::optional<DisplayUnit>> units;
  for (const std::string& c : columns) units.push_back(column_unit(files, c));
  std::vector<std::vector<std::string>> rows;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    std::vector<std::string> cells;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& text = table.text(r, columns[c]);
      const double number = table.number(r, columns[c]);
      if (text.empty() || text == "nan") {
        cells.emplace_back();
      } else if (units[c] && std::isfinite(number)) {
        cells.push_back(rounded(number * units[c]->scale, kTableDigits));
      } else {
        cells.push_back(text);
      }
    }
    rows.push_back(std::move(cells));
  }
  return rows;
}

void write_display_tables(const CampaignFiles& files) {
  const fs::path folder = files.directory / "tables";
  fs::create_directories(folder);
  const auto write = [&](const csv::CsvFile& stored, const std::string& name) {
    std::vector<std::string> header;
    for (const std::string& c : stored.header()) {
      const std::optional<DisplayUnit> unit = column_unit(files, c);
      header.push_back(unit && !unit->unit.empty() ? c + " [" + ascii_unit(*unit) + "]" : c);
    }
    csv::CsvTable table(header);
    for (const std::vector<std::string>& row : display_rows(files, stored, stored.header())) {
      table.add_row(std::vector<csv::CsvCell>(row.begin(), row.end()));
    }
    table.write(folder / name);
  };
  write(files.design, "design.csv");
  write(files.results, "results.csv");
  const fs::path points = files.directory / "points.csv";
  if (fs::exists(points)) write(csv::CsvFile::read(points), "points.csv");
  const fs::path front = analysis_file(files.directory, "pareto.csv");
  if (fs::exists(front)) {
    write(csv::CsvFile::read(front), "pareto.csv");
  } else {
    fs::remove(folder / "pareto.csv");
  }
}

}  // namespace dmls::reports
