#include "optimizer/kriging.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "optimizer/surrogate_json.hpp"

namespace dmls::optimizer {
namespace {

const KrigingHyperparameters& checked(const KrigingHyperparameters& h, Eigen::Index dimension) {
  if (h.length_scales.size() != dimension) {
    throw std::invalid_argument("kriging needs one length-scale per factor: got " +
                                std::to_string(h.length_scales.size()) + " for " +
                                std::to_string(dimension) + " factors");
  }
  if (!h.length_scales.allFinite() || !(h.length_scales.array() > 0.0).all()) {
    throw std::invalid_argument("kriging length-scales must be positive and finite");
  }
  if (!(h.nugget >= 0.0) || !std::isfinite(h.nugget)) {
    throw std::invalid_argument("the kriging nugget must be zero or positive");
  }
  if (!(h.process_variance > 0.0) || !std::isfinite(h.process_variance)) {
    throw std::invalid_argument("the kriging process variance must be positive");
  }
  return h;
}

const TrainingData& enough_for(const TrainingData& data, PolynomialDegree trend) {
  require_points_for_kriging(data, trend);
  return data;
}

/// The data's noise over the process variance (both in response units), or empty.
Eigen::VectorXd relative_noise(const TrainingData& data, double process_variance) {
  if (!data.has_noise()) return {};
  return data.noise_variance() / process_variance;
}

/// What a record's "noise" says about how the model treats noise.
std::string noise_name(bool known_noise, double nugget) {
  if (known_noise) return "replicates";
  return nugget > 0.0 ? "nugget" : "none";
}

}  // namespace

std::string to_string(const KrigingForm& form) {
  return kriging_label(form, false, false);
}

std::string kriging_label(const KrigingForm& form, bool nugget, bool known_noise) {
  std::string label =
      "kriging (" + to_string(form.kernel) + ", " + to_string(form.trend) + " trend";
  if (nugget) label += ", nugget";
  if (known_noise) label += ", replicate noise";
  return label + ")";
}

void require_points_for_kriging(const TrainingData& data, PolynomialDegree trend) {
  require_points_for(data, PolynomialBasis(trend, data.space().dimension()).size(),
                     "kriging (" + to_string(trend) + " trend)");
}

GeneralisedLeastSquares condition_kriging(KernelKind kernel, const Eigen::MatrixXd& cube_points,
                                          const Eigen::MatrixXd& trend, const Eigen::VectorXd& z,
                                          const Eigen::VectorXd& length_scales, double nugget,
                                          const Eigen::VectorXd& relative_noise) {
  Eigen::MatrixXd r = correlation(kernel, cube_points, cube_points, length_scales);
  r.diagonal().array() += nugget;
  if (relative_noise.size() > 0) r.diagonal() += relative_noise;
  return GeneralisedLeastSquares(std::move(r), trend, z);
}

Kriging::Kriging(TrainingData data, KrigingForm form, KrigingHyperparameters hyperparameters)
    : data_(std::move(data)),
      form_(form),
      hyperparameters_(checked(hyperparameters, data_.space().dimension())),
      basis_(form.trend, data_.space().dimension()),
      scale_(Standardisation::of(enough_for(data_, form.trend).y())),
      gls_(condition_kriging(form.kernel, data_.cube_x(), basis_.evaluate(data_.cube_x()),
                             scale_.apply(data_.y()), hyperparameters_.length_scales,
                             hyperparameters_.nugget,
                             relative_noise(data_, hyperparameters_.process_variance))),
      loo_(closed_form_loo()) {}

std::string Kriging::name() const {
  return kriging_label(form_, hyperparameters_.nugget > 0.0, data_.has_noise());
}

double Kriging::log_likelihood() const {
  if (!data_.has_noise()) return gls_.profile_log_likelihood();
  return gls_.log_likelihood(hyperparameters_.process_variance / (scale_.sd * scale_.sd));
}

Eigen::VectorXd Kriging::mean(const Eigen::MatrixXd& x) const {
  const Eigen::MatrixXd cube = data_.space().cube().to_cube(x);
  const Eigen::MatrixXd cross =
      correlation(form_.kernel, cube, data_.cube_x(), hyperparameters_.length_scales);
  return scale_.restore(basis_.evaluate(cube) * gls_.beta() + cross * gls_.weights());
}

Prediction Kriging::predict(const Eigen::MatrixXd& x) const {
  const Eigen::MatrixXd cube = data_.space().cube().to_cube(x);
  const Eigen::MatrixXd cross =
      correlation(form_.kernel, data_.cube_x(), cube, hyperparameters_.length_scales);
  const Eigen::MatrixXd trend = basis_.evaluate(cube);
  const Eigen::VectorXd z = trend * gls_.beta() + cross.transpose() * gls_.weights();
  const double variance = hyperparameters_.process_variance;
  const Eigen::VectorXd sd = (variance * gls_.variance_factor(cross, trend)).cwiseSqrt();
  double run_noise = variance * hyperparameters_.nugget;
  if (data_.has_noise()) run_noise += data_.pooled_run_variance();
  return {scale_.restore(z), sd, run_noise};
}

Validation Kriging::closed_form_loo() const {
  const Eigen::VectorXd precision = gls_.loo_precision();
  const double variance = hyperparameters_.process_variance;
  const Eigen::VectorXd loo_residual = scale_.sd * gls_.weights().cwiseQuotient(precision);
  return validation_of(data_.y(), data_.y() - loo_residual,
                       (variance * precision.cwiseInverse()).cwiseSqrt());
}

std::unique_ptr<Surrogate> Kriging::refit(TrainingData data) const {
  return std::make_unique<Kriging>(std::move(data), form_, hyperparameters_);
}

nlohmann::json Kriging::to_json() const {
  nlohmann::json record = surrogate_record(*this, "kriging");
  const Eigen::VectorXd& scales = hyperparameters_.length_scales;
  // In response units: the constant term (always first) carries the response mean.
  std::vector<double> trend(gls_.beta().data(), gls_.beta().data() + gls_.beta().size());
  for (double& value : trend) value *= scale_.sd;
  trend.front() += scale_.mean;
  record["kriging"] = {
      {"kernel", to_string(form_.kernel)},
      {"trend", to_string(form_.trend)},
      {"length_scales", std::vector<double>(scales.data(), scales.data() + scales.size())},
      {"nugget", hyperparameters_.nugget},
      {"noise", noise_name(data_.has_noise(), hyperparameters_.nugget)},
      {"process_variance", hyperparameters_.process_variance},
      {"jitter", jitter()},
      {"log_likelihood", log_likelihood()},
      {"trend_terms", basis_.term_names(data_.space().names())},
      {"trend_coefficients", trend}};
  return record;
}

std::unique_ptr<Kriging> Kriging::from_json(const nlohmann::json& record) {
  const nlohmann::json& section = record.at("kriging");
  const auto scales = section.at("length_scales").get<std::vector<double>>();
  KrigingHyperparameters hyperparameters{
      Eigen::Map<const Eigen::VectorXd>(scales.data(), static_cast<Eigen::Index>(scales.size())),
      section.at("nugget").get<double>(), section.at("process_variance").get<double>()};
  const KrigingForm form{kernel_kind_from_name(section.at("kernel").get<std::string>()),
                         polynomial_degree_from_name(section.at("trend").get<std::string>())};
  TrainingData data = training_data_from_json(record);
  if (section.value("noise", "") == "replicates" && !data.has_noise()) {
    throw std::invalid_argument(
        "a kriging record with replicate noise needs the training data's noise_variance and "
        "replicates");
  }
  return std::make_unique<Kriging>(std::move(data), form, std::move(hyperparameters));
}

}  // namespace dmls::optimizer
