#pragma once
// Stationary correlation functions for kriging, with one length-scale per factor.

#include <Eigen/Core>
#include <string>

namespace dmls::optimizer {

enum class KernelKind {
  squared_exponential,  ///< exp(-r²/2): infinitely smooth responses
  matern52,  ///< (1 + √5 r + 5r²/3) exp(-√5 r): twice differentiable, better conditioned
};

/// "squared_exponential", "matern52".
std::string to_string(KernelKind kind);
/// The inverse of to_string; throws std::invalid_argument listing the names.
KernelKind kernel_kind_from_name(const std::string& name);

/// The correlation between every row of a and every row of b (unit-cube coordinates) for
/// r = |(a_i - b_j) / length_scales|.
Eigen::MatrixXd correlation(KernelKind kind, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                            const Eigen::VectorXd& length_scales);

}  // namespace dmls::optimizer
