#include "optimizer/model_selection.hpp"

#include <array>
#include <stdexcept>

namespace dmls::optimizer {
namespace {

/// The polynomial surfaces a campaign may name. A constant surface fits no factor effect, so it
/// is no model to choose (PolynomialSurface still builds one, and surrogate.json still reads one).
constexpr std::array kNamedDegrees = {PolynomialDegree::linear, PolynomialDegree::interactions,
                                      PolynomialDegree::quadratic};
constexpr const char* kAuto = "auto";
constexpr const char* kKriging = "kriging";

struct Fitter {
  const TrainingData& data;
  std::unique_ptr<Surrogate> operator()(PolynomialDegree degree) const {
    return std::make_unique<PolynomialSurface>(data, degree);
  }
  std::unique_ptr<Surrogate> operator()(const KrigingOptions& options) const {
    return fit_kriging(data, options);
  }
};

/// The name the model fitted to these data will have (Kriging::name), known before fitting so
/// that a candidate which fails is named alike.
std::string label(const ModelSpec& spec, const TrainingData& data) {
  if (const auto* degree = std::get_if<PolynomialDegree>(&spec)) return to_string(*degree);
  const auto& options = std::get<KrigingOptions>(spec);
  return kriging_label(options.form, options.estimate_nugget, data.has_noise());
}

std::vector<ModelSpec> candidates_with(const KrigingOptions& kriging) {
  KrigingOptions matern = kriging;
  matern.form.kernel = KernelKind::matern52;
  KrigingOptions gaussian = kriging;
  gaussian.form.kernel = KernelKind::squared_exponential;
  std::vector<ModelSpec> candidates{PolynomialDegree::linear, PolynomialDegree::interactions,
                                    PolynomialDegree::quadratic, matern, gaussian};
  // After the interpolators, so that it wins only when leave-one-out strictly prefers smoothing;
  // when the nugget is already asked for, the Matérn candidate above is this one.
  if (!kriging.estimate_nugget) {
    KrigingOptions smoothing = matern;
    smoothing.estimate_nugget = true;
    candidates.emplace_back(smoothing);
  }
  return candidates;
}

}  // namespace

std::vector<std::string> model_names() {
  std::vector<std::string> names{kAuto};
  for (const PolynomialDegree degree : kNamedDegrees) names.push_back(to_string(degree));
  names.emplace_back(kKriging);
  return names;
}

ModelSpec model_from_name(const std::string& name, const KrigingOptions& kriging) {
  if (name == kKriging) return kriging;
  for (const PolynomialDegree degree : kNamedDegrees) {
    if (name == to_string(degree)) return degree;
  }
  std::string known;
  for (const std::string& model : model_names()) known += (known.empty() ? "" : ", ") + model;
  throw std::invalid_argument("unknown model '" + name + "'; use one of " + known);
}

std::unique_ptr<Surrogate> fit_model(const TrainingData& data, const ModelSpec& spec) {
  return std::visit(Fitter{data}, spec);
}

SurrogateFactory factory_for(ModelSpec spec) {
  return [spec = std::move(spec)](const TrainingData& data) { return fit_model(data, spec); };
}

SurrogateFactory refit_anew(std::shared_ptr<const Surrogate> model) {
  if (const auto* kriging = dynamic_cast<const Kriging*>(model.get())) {
    KrigingOptions options;
    options.form = kriging->form();
    // A fitted nugget is positive (at least its lower bound); an interpolator's is exactly 0.
    options.estimate_nugget = kriging->hyperparameters().nugget > 0.0;
    return [options](const TrainingData& data) -> std::unique_ptr<Surrogate> {
      return fit_kriging(data, options);
    };
  }
  return [model = std::move(model)](const TrainingData& data) { return model->refit(data); };
}

std::vector<ModelSpec> default_candidates() {
  return candidates_with({});
}

Selection select_by_loo(const TrainingData& data, const std::vector<ModelSpec>& candidates) {
  // A constant response fails every candidate for the same reason: say it once.
  Standardisation::of(data.y());
  Selection selection;
  std::string failures;
  for (const ModelSpec& spec : candidates) {
    CandidateFit record{label(spec, data)};
    try {
      std::unique_ptr<Surrogate> model = fit_model(data, spec);
      record.loo_rmse = model->leave_one_out().rmse;
      if (!selection.model || record.loo_rmse < selection.model->leave_one_out().rmse) {
        selection.model = std::move(model);
      }
    } catch (const std::invalid_argument& error) {
      record.failure = error.what();
      failures += "\n  " + record.name + ": " + record.failure;
    }
    selection.candidates.push_back(std::move(record));
  }
  if (!selection.model)
    throw std::invalid_argument("no candidate model could be fitted:" + failures);
  return selection;
}

Selection fit_by_name(const TrainingData& data, const std::string& model,
                      const KrigingOptions& kriging) {
  if (model == kAuto) return select_by_loo(data, candidates_with(kriging));
  const ModelSpec spec = model_from_name(model, kriging);
  Selection selection{fit_model(data, spec), {}};
  selection.candidates.push_back({label(spec, data), selection.model->leave_one_out().rmse, ""});
  return selection;
}

}  // namespace dmls::optimizer
