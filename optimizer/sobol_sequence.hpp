#pragma once
// Low-discrepancy points in the unit cube (GSL's Sobol' generator).
//
// Sobol' points fill the cube far more evenly than random ones, so integrals (sensitivity
// indices) converge nearly as 1/n and a handful of optimiser starts cover the space.

#include <Eigen/Core>

namespace dmls::optimizer {

/// The first n points (rows) of the d-dimensional Sobol' sequence, starting at (0.5, ..., 0.5).
/// Throws std::invalid_argument for d outside [1, 40], GSL's limit.
Eigen::MatrixXd sobol_sequence(Eigen::Index n, Eigen::Index d);

}  // namespace dmls::optimizer
