#pragma once
// The campaign's optimisation problem on its surrogates, its optimum and optimum.json.
//
// The objective is a response's surrogate mean; constraints on responses use their surrogates,
// constraints on derived columns (energy density, build rate) their exact formulas. The optimum
// is then checked by a real simulation (the verification point), and optimum.json sets the
// prediction, with the surrogate's uncertainty, beside the simulated value.

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "campaign/analyse/analysis_settings.hpp"
#include "campaign/analyse/response_models.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/store/campaign_store.hpp"
#include "optimizer/optimise.hpp"

namespace dmls::campaign {

/// Objective, constraints and search space of a campaign, ready for optimizer::optimise.
struct CampaignProblem {
  optimizer::SearchSpace space;
  optimizer::PointFunction objective{};
  std::vector<optimizer::Constraint> constraints{};
  /// The constraints on derived columns only (exact functions, known without a surrogate).
  std::vector<optimizer::Constraint> derived_constraints{};
  /// The constraints on modelled responses, as models with limits (for refinement).
  std::vector<optimizer::FeasibilityModel> modelled_constraints{};
  /// optimize.trade_off's value (exact for a derived column, else its surrogate's mean), and
  /// the constraints its front keeps: all but those on the trade-off itself, which the front
  /// shows the price of.
  optimizer::PointFunction trade_off{};
  std::vector<optimizer::Constraint> front_constraints{};
};

/// Builds the problem from the settings and the fitted surrogates. Throws config::InputError at
/// the [optimize] key at fault.
CampaignProblem make_problem(const config::Config& config, const AnalysisSettings& settings,
                             const Plan& plan, const ResponseFits& fits);

/// The optimum of the problem (global search, then local polish).
optimizer::OptimisationResult find_optimum(const config::Config& config,
                                           const AnalysisSettings& settings,
                                           const CampaignProblem& problem);

/// The point to simulate for verification: the optimum, whole-number factors rounded.
Eigen::VectorXd verification_point(const Plan& plan, const optimizer::OptimisationResult& optimum);

/// optimum.json: the optimum, each fitted response's prediction there, and, when the
/// verification point (id) has run, the simulated values (the mean of its replicates) against
/// the predictions, and a point already run that is better than it (better_point.hpp).
nlohmann::json optimum_json(const config::Config& config, const AnalysisSettings& settings,
                            const Plan& plan, const ResponseFits& fits,
                            const optimizer::OptimisationResult& optimum,
                            std::optional<int> verification, const Records& records);

}  // namespace dmls::campaign
