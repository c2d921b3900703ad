#pragma once
// Generalised least squares of responses on a trend under a correlation matrix: the algebra
// behind kriging's likelihood, predictor and leave-one-out formulas.
//
// Everything is whitened by the Cholesky factor L of R (R = L L^T) and the whitened trend is
// factored by QR, so no inverse of R or of F^T R^-1 F is ever formed.

#include <Eigen/Core>
#include <Eigen/QR>

#include "optimizer/robust_cholesky.hpp"

namespace dmls::optimizer {

/// beta = argmin |L^-1 (z - F beta)|, the weights alpha = R^-1 (z - F beta) and the profile
/// variance |L^-1 (z - F beta)|^2 / n for correlation R, trend values F (n × p) and responses z.
class GeneralisedLeastSquares {
 public:
  /// Throws std::invalid_argument if R is singular beyond jitter or the trend is not identifiable.
  GeneralisedLeastSquares(Eigen::MatrixXd correlation, const Eigen::MatrixXd& trend,
                          const Eigen::VectorXd& z);

  const Eigen::VectorXd& beta() const { return beta_; }
  const Eigen::VectorXd& weights() const { return alpha_; }
  double profile_variance() const { return profile_variance_; }
  double jitter() const { return cholesky_.jitter(); }
  /// The concentrated log-likelihood -(n log(2 pi sigma^2) + n + log det R) / 2.
  double profile_log_likelihood() const;
  /// The log-likelihood -(n log(2 pi s) + n sigma^2 / s + log det R) / 2 when the covariance is
  /// s R for a given s rather than the profile maximiser sigma^2: needed when R itself depends on
  /// s (known noise added to the correlation), so s cannot be profiled out.
  double log_likelihood(double variance) const;
  /// Kriging variance over the process variance at new points with cross-correlations `cross`
  /// (n × m) and trend values `trend` (m × p): 1 - r^T R^-1 r + u^T (F^T R^-1 F)^-1 u with
  /// u = f - F^T R^-1 r. The last term is the uncertainty of the estimated trend.
  Eigen::VectorXd variance_factor(const Eigen::MatrixXd& cross, const Eigen::MatrixXd& trend) const;
  /// The diagonal of R^-1 - R^-1 F (F^T R^-1 F)^-1 F^T R^-1, Dubrule's leave-one-out divisors.
  Eigen::VectorXd loo_precision() const;

 private:
  RobustCholesky cholesky_;
  Eigen::MatrixXd whitened_trend_;  ///< L^-1 F
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> trend_qr_;
  Eigen::VectorXd beta_;
  Eigen::VectorXd alpha_;
  double profile_variance_ = 0.0;
};

}  // namespace dmls::optimizer
