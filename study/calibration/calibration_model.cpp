#include "calibration/calibration_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace dmls::calibration {

CalibrationModel::CalibrationModel(
    const CalibrationSettings& settings, const CalibrationPlan& plan,
    std::map<std::string, std::shared_ptr<const optimizer::Surrogate>> surrogates)
    : settings_(settings), plan_(plan), surrogates_(std::move(surrogates)) {
  for (const Observation& o : settings_.observations) {
    if (!surrogates_.count(o.response)) {
      throw std::invalid_argument("no surrogate of " + o.response + ", which " + o.key() +
                                  " observes");
    }
    if (!o.held_out) fitted_.push_back(&o);
    row_settings_.push_back(
        {plan_.index_of(o.at),
         o.reference ? std::optional<std::size_t>(plan_.index_of(*o.reference)) : std::nullopt});
  }
}

RowPrediction CalibrationModel::at(const std::string& response, const Eigen::VectorXd& theta,
                                   std::size_t setting) const {
  const Eigen::VectorXd x = plan_.point(theta, setting);
  const optimizer::Prediction p = surrogates_.at(response)->predict(x.transpose());
  return {p.mean(0), std::sqrt(p.sd(0) * p.sd(0) + p.noise_variance)};
}

RowPrediction CalibrationModel::predict(const Observation& row,
                                        const Eigen::VectorXd& theta) const {
  const RowSettings& settings = row_settings_.at(row.row - 1);
  const RowPrediction top = at(row.response, theta, settings.at);
  if (!settings.reference) return top;
  const RowPrediction bottom = at(row.response, theta, *settings.reference);
  const double ratio = top.mean / bottom.mean;
  // First order: (sd_r / r)² = (sd_a / a)² + (sd_b / b)², the two predictions independent.
  const double relative = std::hypot(top.sd / top.mean, bottom.sd / bottom.mean);
  return {ratio, std::abs(ratio) * relative};
}

Eigen::VectorXd CalibrationModel::residuals(const Eigen::VectorXd& theta) const {
  Eigen::VectorXd r(static_cast<Eigen::Index>(fitted_.size()));
  for (std::size_t i = 0; i < fitted_.size(); ++i) {
    const RowPrediction p = predict(*fitted_[i], theta);
    r(static_cast<Eigen::Index>(i)) =
        (p.mean - fitted_[i]->value) / std::hypot(fitted_[i]->uncertainty, p.sd);
  }
  return r;
}

double CalibrationModel::log_posterior(const Eigen::VectorXd& theta) const {
  double log_density = 0.0;
  for (std::size_t j = 0; j < settings_.parameters.size(); ++j) {
    log_density +=
        optimizer::log_prior(settings_.parameters[j].prior, theta(static_cast<Eigen::Index>(j)));
  }
  if (!std::isfinite(log_density)) return -std::numeric_limits<double>::infinity();
  for (const Observation* o : fitted_) {
    const RowPrediction p = predict(*o, theta);
    const double variance = o->uncertainty * o->uncertainty + p.sd * p.sd;
    const double d = p.mean - o->value;
    log_density -= 0.5 * (d * d / variance + std::log(2.0 * std::numbers::pi * variance));
  }
  return log_density;
}

}  // namespace dmls::calibration
