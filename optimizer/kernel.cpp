#include "optimizer/kernel.hpp"

#include <cmath>
#include <stdexcept>

namespace dmls::optimizer {
namespace {

double correlation_at(KernelKind kind, double squared_distance) {
  switch (kind) {
    case KernelKind::squared_exponential:
      return std::exp(-0.5 * squared_distance);
    case KernelKind::matern52: {
      const double r = std::sqrt(5.0 * squared_distance);
      return (1.0 + r + r * r / 3.0) * std::exp(-r);
    }
  }
  throw std::logic_error("unhandled kernel");
}

}  // namespace

std::string to_string(KernelKind kind) {
  switch (kind) {
    case KernelKind::squared_exponential:
      return "squared_exponential";
    case KernelKind::matern52:
      return "matern52";
  }
  throw std::logic_error("unhandled kernel");
}

KernelKind kernel_kind_from_name(const std::string& name) {
  for (const KernelKind kind : {KernelKind::squared_exponential, KernelKind::matern52}) {
    if (to_string(kind) == name) return kind;
  }
  throw std::invalid_argument("unknown kernel '" + name + "'; use squared_exponential or matern52");
}

Eigen::MatrixXd correlation(KernelKind kind, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                            const Eigen::VectorXd& length_scales) {
  const Eigen::RowVectorXd inverse = length_scales.cwiseInverse().transpose();
  const Eigen::MatrixXd sa = a.array().rowwise() * inverse.array();
  const Eigen::MatrixXd sb = b.array().rowwise() * inverse.array();
  Eigen::MatrixXd result(a.rows(), b.rows());
  for (Eigen::Index j = 0; j < b.rows(); ++j) {
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      result(i, j) = correlation_at(kind, (sa.row(i) - sb.row(j)).squaredNorm());
    }
  }
  return result;
}

}  // namespace dmls::optimizer
