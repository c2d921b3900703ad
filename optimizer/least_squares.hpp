#pragma once
// Weighted non-linear least squares: the parameters that bring a model closest to measurements
// of known uncertainty, and how well the measurements pin them down.
//
// A calibration compares a model with measurements y_i of standard uncertainty u_i. Dividing
// each misfit by its u_i makes the residuals standardised, so chi² = Σ r_i² is the measurements'
// own yardstick (about n - p for a model that fits within the uncertainties) and (JᵀJ)⁻¹ is the
// parameters' covariance without any rescaling. The search runs from several starts because a
// model of a melt pool can have more than one basin, and on the unit cube of the bounds because
// an absorptivity of 0.3, a depth of 3e-5 m and a temperature of 1700 K must weigh alike.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "optimizer/optimise.hpp"

namespace dmls::optimizer {

/// Standardised residuals r_i(theta) = (model_i(theta) - observed_i) / u_i, one per observation.
/// Must return the same number of finite values for every theta within the bounds.
using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd& theta)>;

/// How the fit searches and differentiates.
struct LeastSquaresOptions {
  /// The first start is the box centre; the others a Sobol' spread over the box, rotated by a
  /// random shift drawn from `seed` (deterministic for a seed).
  int starts = 8;
  int evaluations_per_start = 2000;  ///< of the residual function, per local search
  unsigned long seed = 1;
  std::string algorithm{};  ///< an NLopt local derivative-free algorithm (LN_...); empty: LN_BOBYQA
  /// Finite-difference step of the Jacobian, as a fraction of each parameter's box width (central
  /// differences, one-sided where a central step would leave the box).
  double relative_step = 1e-6;
  /// A singular value of the unit-cube Jacobian below this fraction of the largest counts as zero
  /// (rank and pseudo-inverse). Above the finite-difference error of J (about 1e-10 relative), far
  /// below any direction the data determine.
  double rank_tolerance = 1e-8;
  /// A parameter within this fraction of its box width of a bound is on it.
  double bound_tolerance = 1e-6;
};

/// The best fit and its linearised uncertainty.
struct LeastSquaresFit {
  Eigen::VectorXd theta{};      ///< best fit
  double chi2 = 0.0;            ///< Σ r_i² at theta
  int dof = 0;                  ///< observations - parameters (may be <= 0)
  Eigen::VectorXd residuals{};  ///< standardised, at theta
  Eigen::MatrixXd jacobian{};   ///< d r_i / d theta_j at theta (observations × parameters)
  /// (JᵀJ)⁻¹: the u_i are taken as known, so no rescaling by chi²/dof. When J is rank-deficient,
  /// the pseudo-inverse, which gives the unidentified directions zero variance: read `rank` first.
  Eigen::MatrixXd covariance{};
  Eigen::VectorXd sd{};           ///< sqrt(diag(covariance))
  Eigen::MatrixXd correlation{};  ///< of covariance; 0 off the diagonal for a zero sd
  /// covariance × chi²/dof, for u_i known only up to a common factor (estimated from the misfit);
  /// empty when dof <= 0.
  Eigen::MatrixXd scaled_covariance{};
  Eigen::VectorXd scaled_sd{};  ///< sqrt(diag(scaled_covariance)); empty when dof <= 0
  int rank = 0;                 ///< numerical rank of J: < parameters when not all are identifiable
  /// Unit-cube directions (columns, unit length; u_j = (theta_j - lower_j) / width_j) along which
  /// the residuals do not change: the right singular vectors of the zero singular values.
  Eigen::MatrixXd unidentified_directions{};
  std::vector<BoundStatus> bound_status{};  ///< per parameter, as optimise() reports them
  int evaluations = 0;                      ///< of the residual function, Jacobian included
  std::vector<double> start_chi2{};         ///< chi² reached from each start, in start order
};

/// Minimises chi²(theta) = Σ r_i(theta)² over lower <= theta <= upper with NLopt from
/// options.starts starts, keeps the best (the earliest start on a tie), and linearises there.
/// Throws std::invalid_argument for bounds that are not finite or not lower < upper, sizes that
/// differ, no observations, options out of range (starts or evaluations < 1, a relative step
/// outside (0, 0.5), a tolerance outside (0, 1), an algorithm that is not LN_...), or residuals
/// whose count changes; std::domain_error when the residuals are not finite.
LeastSquaresFit weighted_least_squares(const ResidualFunction& residuals,
                                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                       const LeastSquaresOptions& options = {});

}  // namespace dmls::optimizer
