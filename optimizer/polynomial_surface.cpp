#include "optimizer/polynomial_surface.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "optimizer/leverage.hpp"
#include "optimizer/surrogate_json.hpp"

namespace dmls::optimizer {
namespace {

Eigen::MatrixXd checked_design(const TrainingData& data, const PolynomialBasis& basis) {
  require_points_for(data, basis.size(), to_string(basis.degree()));
  return basis.evaluate(data.cube_x());
}

}  // namespace

PolynomialSurface::PolynomialSurface(TrainingData data, PolynomialDegree degree)
    : data_(std::move(data)),
      basis_(degree, data_.space().dimension()),
      scale_(Standardisation::of(data_.y())),
      qr_(checked_design(data_, basis_)) {
  const Eigen::Index n = data_.size();
  const Eigen::Index p = basis_.size();
  if (qr_.rank() < p) {
    throw std::invalid_argument("the design points do not determine the " + name() +
                                " model's coefficients (rank " + std::to_string(qr_.rank()) +
                                " < " + std::to_string(p) +
                                "): points repeat or lie on a lower-dimensional set; add points "
                                "that vary every factor or choose a smaller model");
  }
  const Eigen::VectorXd z = scale_.apply(data_.y());
  beta_ = qr_.solve(z);
  // The hat matrix is Q Q^T for the thin Q: the residual is z - Q Q^T z and the leverages are
  // the squared row norms of Q.
  const Eigen::MatrixXd thin_q = qr_.householderQ() * Eigen::MatrixXd::Identity(n, p);
  const Eigen::VectorXd residual = z - thin_q * (thin_q.transpose() * z);
  residual_variance_ = residual.squaredNorm() / static_cast<double>(n - p);
  loo_ = closed_form_loo(residual, thin_q.rowwise().squaredNorm());
  tabulate_coefficients();
  compute_statistics(residual);
}

Validation PolynomialSurface::closed_form_loo(const Eigen::VectorXd& residual,
                                              const Eigen::VectorXd& hat) const {
  const Eigen::Index n = data_.size();
  const auto p = static_cast<double>(basis_.size());
  const double sse = residual.squaredNorm();
  Eigen::VectorXd prediction(n);
  Eigen::VectorXd sd(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double loo_residual = residual(i) / (1.0 - hat(i));
    // The residual variance of the fit without point i, then the variance of predicting a new
    // observation there: s_(i)^2 (1 + h_(i)) = s_(i)^2 / (1 - h_ii).
    const double s2_without = (sse - residual(i) * loo_residual) / (static_cast<double>(n) - p - 1);
    prediction(i) = data_.y()(i) - scale_.sd * loo_residual;
    sd(i) = scale_.sd * std::sqrt(s2_without / (1.0 - hat(i)));
  }
  return validation_of(data_.y(), std::move(prediction), std::move(sd));
}

void PolynomialSurface::tabulate_coefficients() {
  const std::vector<std::string> terms = basis_.term_names();
  const std::vector<std::string> factors = basis_.term_names(data_.space().names());
  const Eigen::VectorXd variance =
      residual_variance_ * leverages(qr_, Eigen::MatrixXd::Identity(basis_.size(), basis_.size()));
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const auto j = static_cast<Eigen::Index>(k);
    // Term 0 is the constant, which carries the response mean.
    const double value = scale_.sd * beta_(j) + (k == 0 ? scale_.mean : 0.0);
    coefficients_.push_back({terms[k], factors[k], value, scale_.sd * std::sqrt(variance(j))});
  }
}

void PolynomialSurface::compute_statistics(const Eigen::VectorXd& residual) {
  const auto n = static_cast<double>(data_.size());
  const auto p = static_cast<double>(basis_.size());
  // On standardised responses the total sum of squares is n.
  const double sse = residual.squaredNorm();
  statistics_.r2 = 1.0 - sse / n;
  statistics_.adjusted_r2 = 1.0 - (sse / (n - p)) / (n / (n - 1.0));
  statistics_.press = loo_.residual.squaredNorm();
  statistics_.q2 = loo_.q2;
  statistics_.residual_sd = scale_.sd * std::sqrt(residual_variance_);
}

Eigen::VectorXd PolynomialSurface::mean(const Eigen::MatrixXd& x) const {
  return scale_.restore(basis_.evaluate(data_.space().cube().to_cube(x)) * beta_);
}

Prediction PolynomialSurface::predict(const Eigen::MatrixXd& x) const {
  const Eigen::MatrixXd values = basis_.evaluate(data_.space().cube().to_cube(x));
  const Eigen::VectorXd sd =
      scale_.sd * (residual_variance_ * leverages(qr_, values.transpose())).cwiseSqrt();
  return {scale_.restore(values * beta_), sd, scale_.sd * scale_.sd * residual_variance_};
}

std::unique_ptr<Surrogate> PolynomialSurface::refit(TrainingData data) const {
  return std::make_unique<PolynomialSurface>(std::move(data), basis_.degree());
}

nlohmann::json PolynomialSurface::to_json() const {
  nlohmann::json record = surrogate_record(*this, name());
  for (const Coefficient& c : coefficients_) {
    record["coefficients"].push_back({{"term", c.term},
                                      {"factors", c.factors},
                                      {"value", c.value},
                                      {"standard_error", c.standard_error}});
  }
  record["statistics"] = {{"r2", statistics_.r2},
                          {"adjusted_r2", statistics_.adjusted_r2},
                          {"press", statistics_.press},
                          {"q2", statistics_.q2},
                          {"residual_sd", statistics_.residual_sd}};
  return record;
}

std::unique_ptr<PolynomialSurface> PolynomialSurface::from_json(const nlohmann::json& record) {
  return std::make_unique<PolynomialSurface>(
      training_data_from_json(record),
      polynomial_degree_from_name(record.at("model").get<std::string>()));
}

}  // namespace dmls::optimizer
