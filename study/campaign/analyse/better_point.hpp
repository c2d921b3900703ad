#pragma once
// Whether a point already run beats the verified optimum, and how surely.
//
// The optimum is the optimum of the surrogate's mean, never the best noisy observation; but a
// user must hear when a point the campaign already ran did better than the verified optimum,
// since the model then missed something. "Better" is judged on the objective's replicate means,
// among the points that meet every constraint (derived columns exactly, modelled responses by
// their means), with a one-sided test of the difference: Welch's t-test when both points have
// two or more replicates, else a z-test with the objective surrogate's per-run noise variance.

#include <nlohmann/json.hpp>
#include <optional>

#include "campaign/analyse/analysis_settings.hpp"
#include "campaign/analyse/response_models.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/store/campaign_store.hpp"

namespace dmls::campaign {

/// The significance level below which a better point is said to be better with significance.
inline constexpr double kBetterPointLevel = 0.05;

/// The feasible design or refinement point whose objective mean beats the verification point's
/// by the most, with its mean, standard error, replicate count, the one-sided p-value of the
/// difference (null when no noise is known) and whether it is significant; nothing when no
/// point beats the verification or it has not run.
std::optional<nlohmann::json> better_point_run(const config::Config& config,
                                               const AnalysisSettings& settings, const Plan& plan,
                                               const ResponseFits& fits, int verification,
                                               const Records& records);

}  // namespace dmls::campaign
