#pragma once
// What happens after a campaign's design points have run: refinement rounds, the surrogates,
// the optimum and its verification, the sensitivity tables — each output written to the store.
//
// Points the analysis adds (refinement, verification) are recorded in the manifest before they
// run, and a resumed analysis re-uses them instead of proposing others: re-running a finished
// campaign runs nothing and rewrites the same outputs, since every fit and search is
// deterministic.

#include <functional>
#include <map>

#include "campaign/analyse/analysis_settings.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/store/campaign_store.hpp"

namespace dmls::campaign {

/// Runs the points `count` points from id `first` (already in the plan) and records them.
using RunAddedPoints = std::function<void(int first, int count)>;

/// Fits, refines, optimises, verifies and writes surrogate.json, optimum.json, sensitivity.csv,
/// main_effects.csv and the tables of the surrogates' predictions (surrogate_tables.hpp). `plan`
/// and `records` grow with the added points. Throws config::InputError when the results cannot
/// answer the campaign's question as posed (a response that cannot be fitted, an infeasible
/// optimisation setup).
void analyse_campaign(const config::Config& config, const AnalysisSettings& settings, Plan& plan,
                      const Records& records, const CampaignStore& store,
                      const RunAddedPoints& run_added);

}  // namespace dmls::campaign
