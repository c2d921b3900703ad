#pragma once
// Adaptive refinement of a campaign: the next points to simulate, by expected improvement.
//
// Each round fits kriging to the objective's results so far (whatever surrogate.model says:
// expected improvement needs a model's uncertainty between the points) and proposes a batch
// that maximises expected improvement times the probability that the modelled constraints hold,
// within the derived-column constraints. Refinement stops when the best expected improvement
// falls below a fraction of the objective's observed range. Points that failed are not in the
// fit, so the same data would propose them again: nothing is proposed near them instead.

#include <map>
#include <optional>

#include "campaign/analyse/analysis_settings.hpp"
#include "campaign/analyse/campaign_optimum.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/store/campaign_store.hpp"
#include "optimizer/ego.hpp"

namespace dmls::campaign {

/// The finished points (rows, every factor, factor units) that gave no value of the response
/// `response` (an index into responses()): their simulation failed, or it finished
/// without a finite value of that response. Verification points count too: a simulation that failed
/// there would fail as a refinement point.
Eigen::MatrixXd failed_points(const Plan& plan, const Records& records, std::size_t response);

/// The next batch (rows, every factor, factor units), or nullopt when the improvement ran out.
/// Nothing is proposed within the EGO failure radius of a point of `failed` (failed_points).
std::optional<Eigen::MatrixXd> propose_refinement(const AnalysisSettings& settings,
                                                  const CampaignProblem& problem,
                                                  const optimizer::TrainingData& objective_data,
                                                  const Eigen::MatrixXd& failed);

}  // namespace dmls::campaign
