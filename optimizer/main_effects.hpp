#pragma once
// Main-effect curves: how a response moves with one factor, averaged over all the others.
//
// The curve behind a first-order Sobol' index, and the plot a reader understands at a glance.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/factor_space.hpp"
#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

struct MainEffect {
  std::string factor{};
  Eigen::VectorXd values{};  ///< grid of the factor, factor units (geometric on a log scale)
  Eigen::VectorXd mean{};    ///< E[f | factor = value], over the other factors
};

/// One curve per factor, on `grid_points` evenly spaced unit-cube values from 0 to 1; the mean
/// over the other factors uses `base_samples` Sobol' points. Throws std::invalid_argument for
/// fewer than 2 grid points or 1 base sample.
std::vector<MainEffect> main_effects(const BatchFunction& f, const FactorSpace& space,
                                     Eigen::Index grid_points = 21,
                                     Eigen::Index base_samples = 1024);

}  // namespace dmls::optimizer
