#include "optimizer/validation.hpp"

#include <cmath>
#include <stdexcept>

namespace dmls::optimizer {

Validation validation_of(const Eigen::VectorXd& y, Eigen::VectorXd prediction, Eigen::VectorXd sd) {
  if (prediction.size() != y.size() || sd.size() != y.size()) {
    throw std::invalid_argument("validation needs one prediction and sd per observation");
  }
  Validation v;
  v.residual = y - prediction;
  v.standardised = v.residual.cwiseQuotient(sd);
  v.prediction = std::move(prediction);
  v.sd = std::move(sd);
  const double press = v.residual.squaredNorm();
  v.rmse = std::sqrt(press / static_cast<double>(y.size()));
  v.q2 = 1.0 - press / (y.array() - y.mean()).square().sum();
  return v;
}

}  // namespace dmls::optimizer
