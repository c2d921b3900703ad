#include "campaign/analyse/sensitivity_tables.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

#include "optimizer/main_effects.hpp"
#include "optimizer/sobol_indices.hpp"

namespace dmls::campaign {

SensitivityTables sensitivity_tables(const ResponseFits& fits, unsigned long seed) {
  SensitivityTables tables{csv::CsvTable({"response", "factor", "first_order", "first_order_low",
                                          "first_order_high", "total", "total_low", "total_high"}),
                           csv::CsvTable({"response", "factor", "value", "mean"}),
                           {}};
  optimizer::SobolSettings settings;
  settings.seed = seed;
  for (const ResponseModel& m : fits.models) {
    const std::shared_ptr<const optimizer::Surrogate> model = m.model;
    const optimizer::BatchFunction mean = [model](const Eigen::MatrixXd& x) {
      return model->mean(x);
    };
    const optimizer::FactorSpace& space = model->data().space();
    try {
      const optimizer::SobolIndices indices = optimizer::sobol_indices(mean, space, settings);
      std::vector<double>& totals = tables.total_indices[m.response];
      for (std::size_t j = 0; j < indices.factors.size(); ++j) {
        const optimizer::IndexEstimate& s = indices.first_order[j];
        const optimizer::IndexEstimate& t = indices.total[j];
        tables.indices.add_row(
            {m.response, indices.factors[j], s.value, s.low, s.high, t.value, t.low, t.high});
        totals.push_back(t.value);
      }
    } catch (const std::invalid_argument& problem) {
      spdlog::info("no Sobol' indices of {}: {}", m.response, problem.what());
      continue;
    }
    for (const optimizer::MainEffect& effect : optimizer::main_effects(mean, space)) {
      for (Eigen::Index k = 0; k < effect.values.size(); ++k) {
        tables.main_effects.add_row({m.response, effect.factor, effect.values(k), effect.mean(k)});
      }
    }
  }
  return tables;
}

}  // namespace dmls::campaign
