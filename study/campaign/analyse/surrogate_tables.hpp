#pragma once
// The surrogates' predictions the report draws (docs/reports.md): for each fitted response its
// leave-one-out predictions (loo_<response>.csv), its mean and sd over the two factors that matter
// most (surrogate_grid_<response>.csv) and along each factor (slice_<response>_<factor>.csv),
// the other factors held at one point — the optimum, else the design centre.
//
// The campaign writes them because only it can evaluate the models: the reports read tables and
// never link the optimizer.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "campaign/analyse/response_models.hpp"
#include "csv/csv_table.hpp"

namespace dmls::campaign {

struct SurrogateTable {
  std::string file{};  ///< name in the store
  csv::CsvTable table{std::vector<std::string>{}};
};

/// The centre of the unit cube in factor units (geometric on a log scale).
Eigen::VectorXd design_centre(const optimizer::FactorSpace& space);

/// The tables of every fitted response, through `held` (every factor, factor units). The map is
/// over the two factors of largest total Sobol' index in `total_indices` (response -> one index
/// per factor), over the first two for a response without indices, and absent with one factor.
/// With `constraints` (the optimisation's), the map has a column `margin`: their
/// optimizer::constraint_margin at each grid point, negative where the campaign excludes it.
std::vector<SurrogateTable> surrogate_tables(
    const ResponseFits& fits, const std::map<std::string, std::vector<double>>& total_indices,
    const Eigen::VectorXd& held, const std::vector<optimizer::Constraint>& constraints);

}  // namespace dmls::campaign
