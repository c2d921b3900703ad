#pragma once
// Choosing and fitting a surrogate by name, and `model = "auto"`: the best by leave-one-out.

#include <limits>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "optimizer/kriging_fit.hpp"
#include "optimizer/polynomial_surface.hpp"

namespace dmls::optimizer {

/// A model to fit: a polynomial response surface of some degree, or kriging.
using ModelSpec = std::variant<PolynomialDegree, KrigingOptions>;

/// The names fit_by_name accepts: "auto", "linear", "interactions", "quadratic", "kriging". The
/// input offers exactly these (surrogate.model, campaign::study_schema).
std::vector<std::string> model_names();

/// The model of one of model_names() other than "auto" (kriging with these options). A constant
/// surface fits no factor effect, so it is no model to choose by name (PolynomialSurface still
/// builds one, and surrogate.json still reads one). Throws std::invalid_argument listing the
/// names.
ModelSpec model_from_name(const std::string& name, const KrigingOptions& kriging = {});
std::unique_ptr<Surrogate> fit_model(const TrainingData& data, const ModelSpec& spec);
SurrogateFactory factory_for(ModelSpec spec);

/// A factory fitting models of `model`'s kind to new data with their hyperparameters estimated
/// anew: kriging with the same kernel, trend and nugget choice (known noise comes with the data);
/// any other model (a polynomial has none to estimate) by its refit.
SurrogateFactory refit_anew(std::shared_ptr<const Surrogate> model);

/// linear, interactions, quadratic, kriging (Matérn-5/2), kriging (squared exponential), each
/// with a constant trend, then kriging (Matérn-5/2, constant trend) with an estimated nugget:
/// simplest first, and smoothing last, so that a noisy response without replicates is smoothed
/// when leave-one-out prefers it. Kriging candidates use the data's known noise when there is
/// some (stochastic kriging).
std::vector<ModelSpec> default_candidates();

/// How a candidate fared.
struct CandidateFit {
  std::string name{};
  double loo_rmse = std::numeric_limits<double>::quiet_NaN();
  std::string failure{};  ///< why it could not be fitted (too few points, ...); empty if fitted
};

struct Selection {
  std::unique_ptr<Surrogate> model{};
  std::vector<CandidateFit> candidates{};
};

/// Fits every candidate and keeps the one with the smallest leave-one-out RMSE; a later
/// candidate must be strictly better, so ties go to the simpler. Candidates that cannot be fitted
/// are recorded and skipped. Throws std::invalid_argument, with every candidate's reason, when
/// none can be fitted.
Selection select_by_loo(const TrainingData& data,
                        const std::vector<ModelSpec>& candidates = default_candidates());

/// `model` as in the campaign file: "auto" selects among default_candidates() (with these
/// kriging options; no separate nugget candidate when they already estimate one), any other name
/// fits that model alone.
Selection fit_by_name(const TrainingData& data, const std::string& model,
                      const KrigingOptions& kriging = {});

}  // namespace dmls::optimizer
