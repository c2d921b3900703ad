#pragma once
// The store's tables for people: design.csv, results.csv and points.csv with every factor and
// response in its display unit (the factors' input units: mm, mm/s, W) and a few significant
// digits. report.html shows them, and tables/ holds copies a spreadsheet opens, the unit in each
// header (`laser.hatch [mm]`). The SI tables of the store's root stay as they are, for programs.

#include <optional>
#include <string>
#include <vector>

#include "reports/campaign_files.hpp"

namespace dmls::reports {

/// Significant digits of the display tables: enough to tell neighbouring design points apart.
inline constexpr int kTableDigits = 5;

/// The display unit of a column of design.csv, results.csv or points.csv: a factor's or a
/// response's (points.csv's <response>_mean, _sd and _se too); none for ids, counts and texts.
std::optional<DisplayUnit> column_unit(const CampaignFiles& files, const std::string& column);

/// The cells of `columns` of `csv`: numbers of a column with a unit scaled to it and rounded to
/// kTableDigits, other cells as stored, missing values ("" or nan) empty.
std::vector<std::vector<std::string>> display_rows(const CampaignFiles& files,
                                                   const csv::CsvFile& table,
                                                   const std::vector<std::string>& columns);

/// Writes tables/design.csv, tables/results.csv and (when the store has them) tables/points.csv
/// and tables/pareto.csv (the trade-off's front): display_rows of every column under headers
/// "name [unit]" (ASCII units: mm^2/s).
void write_display_tables(const CampaignFiles& files);

}  // namespace dmls::reports
