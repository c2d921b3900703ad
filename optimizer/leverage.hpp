#pragma once
// Quadratic forms f^T (A^T A)^-1 f from a QR factorisation of A, without forming A^T A.
//
// Least squares (hat-matrix leverages, coefficient and prediction variances) and kriging's trend
// uncertainty all need these; solving with the triangular factor keeps the condition number of A
// rather than squaring it.

#include <Eigen/Core>
#include <Eigen/QR>

namespace dmls::optimizer {

/// f^T (A^T A)^-1 f for every column f of `columns`, where qr factors a full-column-rank A.
/// With A P = Q R this is |R^-T P^T f|^2.
inline Eigen::VectorXd leverages(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr,
                                 const Eigen::MatrixXd& columns) {
  const Eigen::Index p = qr.cols();
  const Eigen::MatrixXd permuted = qr.colsPermutation().transpose() * columns;
  const Eigen::MatrixXd whitened =
      qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>().transpose().solve(permuted);
  return whitened.colwise().squaredNorm().transpose();
}

}  // namespace dmls::optimizer
