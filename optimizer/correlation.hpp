#pragma once
// The correlation matrix of a covariance matrix: how the least-squares fit and the posterior
// both say which parameters the data cannot tell apart.

#include <Eigen/Core>

namespace dmls::optimizer {

/// cov(i, j) / (sd_i sd_j), 1 on the diagonal; 0 off it for a parameter of zero sd.
inline Eigen::MatrixXd correlation_of(const Eigen::MatrixXd& covariance) {
  const Eigen::VectorXd sd = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  Eigen::MatrixXd correlation = Eigen::MatrixXd::Identity(covariance.rows(), covariance.cols());
  for (Eigen::Index i = 0; i < covariance.rows(); ++i) {
    for (Eigen::Index j = 0; j < covariance.cols(); ++j) {
      if (i != j && sd(i) > 0.0 && sd(j) > 0.0) {
        correlation(i, j) = covariance(i, j) / (sd(i) * sd(j));
      }
    }
  }
  return correlation;
}

}  // namespace dmls::optimizer
