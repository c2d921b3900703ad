#pragma once
// Which factors drive each response: Sobol' indices and main-effect curves from the surrogates.
//
// sensitivity.csv has one row per response and factor (first-order and total indices with
// bootstrap confidence intervals); main_effects.csv one row per response, factor and grid value.
// Both are estimated on the surrogates over the whole design space, where thousands of
// evaluations cost nothing.

#include <map>
#include <string>
#include <vector>

#include "campaign/analyse/response_models.hpp"
#include "csv/csv_table.hpp"

namespace dmls::campaign {

struct SensitivityTables {
  csv::CsvTable indices;
  csv::CsvTable main_effects;
  /// Each response's total indices in factor order: which factors its map should show.
  std::map<std::string, std::vector<double>> total_indices{};
};

/// The tables of every fitted response; `seed` makes the bootstrap reproducible. A response
/// whose surrogate is constant over the space has no indices and is left out.
SensitivityTables sensitivity_tables(const ResponseFits& fits, unsigned long seed);

}  // namespace dmls::campaign
