#pragma once
// How well a surrogate predicts points it was not fitted to.
//
// Leave-one-out (closed form, per model) and k-fold cross-validation produce the same record, so
// models of different kinds are compared on one footing.

#include <Eigen/Core>

namespace dmls::optimizer {

/// Out-of-sample predictions of the training points with their summary. rmse and q2 are in the
/// response's units; a standardised residual far beyond ±3 marks a point the model cannot explain.
struct Validation {
  Eigen::VectorXd prediction{};    ///< of each point by a model that did not see it
  Eigen::VectorXd residual{};      ///< observed minus prediction
  Eigen::VectorXd sd{};            ///< predictive sd of the observation, noise included
  Eigen::VectorXd standardised{};  ///< residual / sd
  double rmse = 0.0;               ///< sqrt(mean(residual²))
  double q2 = 0.0;                 ///< 1 - sum(residual²) / sum((y - mean(y))²), predicted R²
};

/// The record of out-of-sample predictions (mean and sd) of the observations y.
Validation validation_of(const Eigen::VectorXd& y, Eigen::VectorXd prediction, Eigen::VectorXd sd);

}  // namespace dmls::optimizer
