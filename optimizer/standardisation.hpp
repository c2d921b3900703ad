#pragma once
// Responses scaled to zero mean and unit standard deviation.
//
// Fitting on standardised responses keeps the numerics (likelihood, least squares tolerances)
// independent of the response's unit — a temperature in K and a fraction in [0, 1] fit alike.

#include <Eigen/Core>

namespace dmls::optimizer {

/// The affine map y -> (y - mean) / sd estimated from a sample, and back.
struct Standardisation {
  double mean = 0.0;
  double sd = 1.0;

  /// Throws std::invalid_argument when the sample is constant: there is nothing to fit.
  static Standardisation of(const Eigen::VectorXd& y);

  Eigen::VectorXd apply(const Eigen::VectorXd& y) const { return (y.array() - mean).matrix() / sd; }
  Eigen::VectorXd restore(const Eigen::VectorXd& z) const {
    return (z.array() * sd + mean).matrix();
  }
};

}  // namespace dmls::optimizer
