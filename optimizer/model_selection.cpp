#include "optimizer/model_selection.hpp"

#include <stdexcept>

namespace dmls::optimizer {
namespace {

struct Fitter {
  const TrainingData& data;
  std::unique_ptr<Surrogate> operator()(PolynomialDegree degree) const {
    return std::make_unique<PolynomialSurface>(data, degree);
  }
  std::unique_ptr<Surrogate> operator()(const KrigingOptions& options) const {
    return fit_kriging(data, options);
  }
};

std::string label(const ModelSpec& spec) {
  if (const auto* degree = std::get_if<PolynomialDegree>(&spec)) return to_string(*degree);
  return to_string(std::get<KrigingOptions>(spec).form);
}

std::vector<ModelSpec> candidates_with(const KrigingOptions& kriging) {
  KrigingOptions matern = kriging;
  matern.form.kernel = KernelKind::matern52;
  KrigingOptions gaussian = kriging;
  gaussian.form.kernel = KernelKind::squared_exponential;
  return {PolynomialDegree::linear, PolynomialDegree::interactions, PolynomialDegree::quadratic,
          matern, gaussian};
}

}  // namespace

ModelSpec model_from_name(const std::string& name, const KrigingOptions& kriging) {
  if (name == "kriging") return kriging;
  try {
    return polynomial_degree_from_name(name);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("unknown model '" + name +
                                "'; use auto, kriging, linear, interactions, quadratic or "
                                "constant");
  }
}

std::unique_ptr<Surrogate> fit_model(const TrainingData& data, const ModelSpec& spec) {
  return std::visit(Fitter{data}, spec);
}

SurrogateFactory factory_for(ModelSpec spec) {
  return [spec = std::move(spec)](const TrainingData& data) { return fit_model(data, spec); };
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
    CandidateFit record{label(spec)};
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
  if (model == "auto") return select_by_loo(data, candidates_with(kriging));
  const ModelSpec spec = model_from_name(model, kriging);
  Selection selection{fit_model(data, spec), {}};
  selection.candidates.push_back({label(spec), selection.model->leave_one_out().rmse, ""});
  return selection;
}

}  // namespace dmls::optimizer
