#pragma once
// The campaign's trade-off (optimize.trade_off): the Pareto front of its objective against a
// second goal on the surrogates, as pareto.csv and optimum.json's `trade_off`.
//
// The front keeps every constraint except those on the trade-off itself, so that it shows what
// such a limit costs: the report draws the limit on the front, and the recommended point (the
// optimum under every constraint) on it.

#include <nlohmann/json.hpp>
#include <optional>

#include "campaign/analyse/analysis_settings.hpp"
#include "campaign/analyse/campaign_optimum.hpp"
#include "campaign/analyse/response_models.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "csv/csv_table.hpp"

namespace dmls::campaign {

struct CampaignFront {
  /// pareto.csv: the factors, the objective's prediction and the sd of one run there, the
  /// trade-off's value and sd (0 for a derived column), and whether the point meets the
  /// trade-off's own limits (1 or 0); SI units, from the objective's optimum to the trade-off's
  /// best.
  csv::CsvTable table{std::vector<std::string>{}};
  /// optimum.json's `trade_off`: the response, its unit and sense, its value at the optimum,
  /// and the front's points (objective, trade-off, the factors in SI).
  nlohmann::json record{};
};

/// The front when the settings name a trade-off; nothing otherwise.
std::optional<CampaignFront> campaign_front(const AnalysisSettings& settings, const Plan& plan,
                                            const ResponseFits& fits,
                                            const CampaignProblem& problem,
                                            const optimizer::OptimisationResult& optimum);

}  // namespace dmls::campaign
