#pragma once
// Cholesky factorisation that survives nearly singular correlation matrices.
//
// Kriging correlation matrices become numerically singular when points nearly coincide or
// length-scales are long; the smallest diagonal jitter that restores a well-conditioned factor
// changes the model less than any failure would.

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace dmls::optimizer {

/// The Cholesky factor L L^T = A + jitter I of a symmetric matrix A, with jitter the first of
/// 0, 1e-12, 1e-11, ..., 1e-6 (times the mean diagonal) that gives a factor with a reciprocal
/// condition estimate of at least 1e-14.
class RobustCholesky {
 public:
  /// Throws std::invalid_argument when even the largest jitter fails.
  explicit RobustCholesky(Eigen::MatrixXd matrix);

  double jitter() const { return jitter_; }
  Eigen::Index size() const { return llt_.rows(); }
  /// L^-1 b.
  Eigen::MatrixXd solve_lower(const Eigen::MatrixXd& b) const;
  /// L^-T b.
  Eigen::MatrixXd solve_upper(const Eigen::MatrixXd& b) const;
  /// log det(A + jitter I).
  double log_determinant() const;

 private:
  Eigen::LLT<Eigen::MatrixXd> llt_;
  double jitter_ = 0.0;
};

}  // namespace dmls::optimizer
