#include "optimizer/generalised_least_squares.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "optimizer/leverage.hpp"

namespace dmls::optimizer {

GeneralisedLeastSquares::GeneralisedLeastSquares(Eigen::MatrixXd correlation,
                                                 const Eigen::MatrixXd& trend,
                                                 const Eigen::VectorXd& z)
    : cholesky_(std::move(correlation)),
      whitened_trend_(cholesky_.solve_lower(trend)),
      trend_qr_(whitened_trend_) {
  if (trend_qr_.rank() < trend.cols()) {
    throw std::invalid_argument(
        "the points do not determine the kriging trend's coefficients; use a constant trend or "
        "add points that vary every factor");
  }
  const Eigen::VectorXd whitened_z = cholesky_.solve_lower(z);
  beta_ = trend_qr_.solve(whitened_z);
  const Eigen::VectorXd whitened_residual = whitened_z - whitened_trend_ * beta_;
  alpha_ = cholesky_.solve_upper(whitened_residual);
  profile_variance_ = whitened_residual.squaredNorm() / static_cast<double>(z.size());
}

double GeneralisedLeastSquares::profile_log_likelihood() const {
  const auto n = static_cast<double>(cholesky_.size());
  return -0.5 * (n * (std::log(2.0 * std::numbers::pi * profile_variance_) + 1.0) +
                 cholesky_.log_determinant());
}

double GeneralisedLeastSquares::log_likelihood(double variance) const {
  const auto n = static_cast<double>(cholesky_.size());
  return -0.5 * (n * (std::log(2.0 * std::numbers::pi * variance) + profile_variance_ / variance) +
                 cholesky_.log_determinant());
}

Eigen::VectorXd GeneralisedLeastSquares::variance_factor(const Eigen::MatrixXd& cross,
                                                         const Eigen::MatrixXd& trend) const {
  const Eigen::MatrixXd w = cholesky_.solve_lower(cross);
  const Eigen::MatrixXd u = trend.transpose() - whitened_trend_.transpose() * w;
  const Eigen::VectorXd factor =
      (1.0 - w.colwise().squaredNorm().array()).matrix().transpose() + leverages(trend_qr_, u);
  return factor.cwiseMax(0.0);
}

Eigen::VectorXd GeneralisedLeastSquares::loo_precision() const {
  const Eigen::Index n = cholesky_.size();
  // Column i of L^-1 is L^-1 e_i, so diag(R^-1)_i = |L^-1 e_i|^2 and the trend correction is the
  // leverage of F~^T L^-1 e_i.
  const Eigen::MatrixXd inverse_factor = cholesky_.solve_lower(Eigen::MatrixXd::Identity(n, n));
  return inverse_factor.colwise().squaredNorm().transpose() -
         leverages(trend_qr_, whitened_trend_.transpose() * inverse_factor);
}

}  // namespace dmls::optimizer
