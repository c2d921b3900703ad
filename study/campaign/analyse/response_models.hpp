#pragma once
// The campaign's response surfaces: one surrogate per response, fitted to the finished points.
//
// Failed points are left out, and so are verification points, so that an optimum's prediction
// is made by a model that has not seen the simulation checking it. The objective and the
// constrained responses must fit (a clear error says why not and what to do); other responses
// that cannot be fitted — constant, too few points — are skipped with their reason.

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/analyse/analysis_settings.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/store/campaign_store.hpp"
#include "campaign/store/point_means.hpp"
#include "optimizer/anova.hpp"
#include "optimizer/model_selection.hpp"
#include "optimizer/noise_summary.hpp"

namespace dmls::campaign {

/// Whether a response's factor effect stands out of its noise: with replicates, one-way ANOVA of
/// the point means against the runs within the points (p below kEffectLevel); without, the
/// surrogate's signal against its noise model (optimizer/noise_summary.hpp).
struct NoiseVerdict {
  optimizer::NoiseSummary summary{};
  std::optional<optimizer::AnovaTest> anova{};
  bool distinguishable = false;
};

/// The significance level of the ANOVA's verdict.
inline constexpr double kEffectLevel = 0.05;

struct ResponseModel {
  std::string response{};
  std::string unit{};
  std::shared_ptr<const optimizer::Surrogate> model{};
  std::vector<optimizer::CandidateFit> candidates{};  ///< how each model of "auto" fared
  NoiseVerdict noise{};
};

/// A point's replicate spread of one response, with the point's row in the plan.
struct PointSpread {
  Eigen::Index row = 0;
  ReplicateSpread spread{};
};

/// The spreads of the successful design and refinement points that have a value of `response`.
std::vector<PointSpread> point_spreads(const Plan& plan, const Records& records,
                                       std::size_t response);

/// The verdict of `model`, fitted to the means of `points`.
NoiseVerdict noise_verdict(const optimizer::Surrogate& model,
                           const std::vector<PointSpread>& points);

/// One line on the verdict, in the response's unit, with what to do when the effect is lost in
/// the noise.
std::string describe_noise(const std::string& response, const std::string& unit,
                           const NoiseVerdict& verdict);

struct ResponseFits {
  std::vector<ResponseModel> models{};
  std::vector<std::pair<std::string, std::string>> skipped{};  ///< response and why
  std::vector<int> used{};                                     ///< ids of the points fitted
  std::vector<int> failed{};                                   ///< ids of failed points, left out

  /// The model of a response, or nullptr.
  const ResponseModel* find(const std::string& response) const;
};

/// The design's factors as the optimizer sees them: key, bounds, scale.
optimizer::FactorSpace factor_space(const Plan& plan);

/// The responses the analysis must fit: those named, the objective, the constrained responses
/// that are not derived columns.
std::vector<std::string> required_responses(const AnalysisSettings& settings, const Plan& plan,
                                            const config::Config& config);

/// Refuses, before anything runs, a design with too few points for the chosen model.
void check_design_size(const config::Config& config, const AnalysisSettings& settings,
                       const Plan& plan);

/// Fits the required responses (and, when none are named, every other that varies). Throws
/// config::InputError (at surrogate.model or the key naming the response) when a required response
/// cannot be fitted, std::runtime_error when no point succeeded.
ResponseFits fit_responses(const config::Config& config, const AnalysisSettings& settings,
                           const Plan& plan, const Records& records);

/// The training data of one response: the mean over the successful replicates of every design
/// and refinement point that has one and, when some point has two or more replicates, the
/// variance of each mean (noise_of_means), so that kriging sees the noise (stochastic kriging).
optimizer::TrainingData response_data(const Plan& plan, const Records& records,
                                      std::size_t response);

/// The training data of the point spreads `points` (point_spreads): the same as response_data.
optimizer::TrainingData training_data(const Plan& plan, const std::vector<PointSpread>& points);

/// sqrt(sd² + noise variance / replicates) at each point: the uncertainty around the prediction
/// of the mean of `replicates` new simulations, which is what a simulated mean is compared
/// against.
Eigen::VectorXd simulation_sd(const optimizer::Prediction& prediction, int replicates = 1);

/// surrogate.json: the factors with their units, and each response's model record.
nlohmann::json surrogates_json(const Plan& plan, const ResponseFits& fits);

}  // namespace dmls::campaign
