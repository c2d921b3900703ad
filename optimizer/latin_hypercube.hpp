#pragma once
// Random Latin-hypercube samples of the unit cube.
//
// Each factor's range is cut into n equal strata and every stratum holds exactly one point, so
// even a small design sees every factor's whole range. Seeded, so designs are reproducible.

#include <Eigen/Core>

namespace dmls::optimizer {

/// n points (rows) in [0, 1]^d, one per stratum of each column, each uniform within its stratum.
/// The same seed gives the same design on every platform (GSL's Mersenne twister).
Eigen::MatrixXd latin_hypercube(Eigen::Index n, Eigen::Index d, unsigned long seed);

}  // namespace dmls::optimizer
