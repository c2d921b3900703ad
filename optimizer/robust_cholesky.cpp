#include "optimizer/robust_cholesky.hpp"

#include <cmath>
#include <stdexcept>

namespace dmls::optimizer {
namespace {

constexpr double min_rcond = 1e-14;
constexpr int first_jitter_exponent = -12;
constexpr int last_jitter_exponent = -6;

bool usable(const Eigen::LLT<Eigen::MatrixXd>& llt) {
  return llt.info() == Eigen::Success && llt.matrixLLT().diagonal().allFinite() &&
         llt.rcond() >= min_rcond;
}

}  // namespace

RobustCholesky::RobustCholesky(Eigen::MatrixXd matrix) {
  llt_.compute(matrix);
  if (usable(llt_)) return;
  const double scale = matrix.diagonal().mean();
  for (int exponent = first_jitter_exponent; exponent <= last_jitter_exponent; ++exponent) {
    const double jitter = scale * std::pow(10.0, exponent);
    matrix.diagonal().array() += jitter - jitter_;
    jitter_ = jitter;
    llt_.compute(matrix);
    if (usable(llt_)) return;
  }
  throw std::invalid_argument(
      "the correlation matrix is numerically singular even with a jitter of 1e-6: points "
      "(nearly) repeat or the length-scales are too long; remove repeated points or allow a "
      "nugget");
}

Eigen::MatrixXd RobustCholesky::solve_lower(const Eigen::MatrixXd& b) const {
  return llt_.matrixL().solve(b);
}

Eigen::MatrixXd RobustCholesky::solve_upper(const Eigen::MatrixXd& b) const {
  return llt_.matrixU().solve(b);
}

double RobustCholesky::log_determinant() const {
  return 2.0 * llt_.matrixLLT().diagonal().array().log().sum();
}

}  // namespace dmls::optimizer
