#pragma once
// The points and responses a surrogate is fitted to.
//
// The campaign hands over a table: one row of factor values per design point and the measured
// response. Checking it once here (sizes, finite values) lets every model assume clean data.
//
// A response measured with replicates (powder-bed realisation noise) also carries how noisy each
// point's mean is, so that models can smooth it by a known amount instead of interpolating the
// noise or guessing its size.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/factor_space.hpp"

namespace dmls::optimizer {

/// Design points x (n × d, factor units, row i is point i) with their responses y (n), on a named
/// factor space, optionally with the known noise of each response. Immutable; subset() and with()
/// make new data for cross-validation and EGO.
class TrainingData {
 public:
  /// Noise unknown: every response is one run (replicates all 1) and has_noise() is false.
  /// Throws std::invalid_argument for no points, mismatched sizes or non-finite values.
  TrainingData(FactorSpace space, Eigen::MatrixXd x, Eigen::VectorXd y);
  /// Noise known: y(i) is the mean of replicates(i) runs (at least 1) and noise_variance(i) the
  /// variance of that mean, s_i^2 / n_i for a sample variance s_i^2 of the runs. Throws
  /// std::invalid_argument as above and for sizes other than y's, non-finite or negative
  /// variances, or replicate counts below 1.
  TrainingData(FactorSpace space, Eigen::MatrixXd x, Eigen::VectorXd y,
               Eigen::VectorXd noise_variance, Eigen::VectorXd replicates);

  const FactorSpace& space() const { return space_; }
  Eigen::Index size() const { return y_.size(); }
  const Eigen::MatrixXd& x() const { return x_; }
  /// x mapped to the unit cube of the space.
  const Eigen::MatrixXd& cube_x() const { return cube_x_; }
  const Eigen::VectorXd& y() const { return y_; }
  /// Whether the responses' noise is known (the five-argument constructor).
  bool has_noise() const { return noise_variance_.size() > 0; }
  /// The variance of each response (a mean of runs); empty when the noise is unknown.
  const Eigen::VectorXd& noise_variance() const { return noise_variance_; }
  /// The runs averaged into each response; all 1 when the noise is unknown.
  const Eigen::VectorXd& replicates() const { return replicates_; }
  /// The noise variance of one run, pooled over the points: sum (n_i - 1) n_i v_i / sum (n_i - 1)
  /// over points with n_i > 1, the pooled within-point variance of one-way ANOVA, since n_i v_i is
  /// point i's sample variance with n_i - 1 degrees of freedom. Without any replicated point the
  /// variances were given rather than measured, and each counts alike: the mean of n_i v_i. NaN
  /// when the noise is unknown: unknown is not zero.
  double pooled_run_variance() const;

  /// The rows listed, in that order, with their noise.
  TrainingData subset(const std::vector<Eigen::Index>& rows) const;
  /// These points and responses followed by the new ones. When the noise is known, each new
  /// response counts as one run with the pooled run variance: EGO's pretended values and new
  /// simulations are single runs, and the pool is the best estimate of one run's noise at a point
  /// not yet replicated. When it is unknown, it stays unknown.
  TrainingData with(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) const;

 private:
  FactorSpace space_;
  Eigen::MatrixXd x_;
  Eigen::MatrixXd cube_x_;
  Eigen::VectorXd y_;
  Eigen::VectorXd noise_variance_;
  Eigen::VectorXd replicates_;
};

/// Throws std::invalid_argument unless data has enough points for a model with this many
/// coefficients: one per coefficient, one to estimate the error and one to leave out.
void require_points_for(const TrainingData& data, Eigen::Index coefficients,
                        const std::string& model);

}  // namespace dmls::optimizer
