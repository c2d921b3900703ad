#pragma once
// Variance-based sensitivity: which factors drive a response, alone and with others.
//
// The first-order index S_i is the share of the response's variance explained by factor i
// alone; the total index ST_i adds every interaction involving i. A factor with a small ST_i can
// be fixed anywhere in its range. Estimated on a surrogate, where the (d + 2) N evaluations are
// cheap.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/factor_space.hpp"
#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

struct SobolSettings {
  Eigen::Index base_samples = 4096;  ///< N: rows of each of the A and B matrices
  int bootstrap_samples = 200;       ///< resamples for the confidence intervals; 0 for none
  double confidence = 0.95;
  unsigned long seed = 1;  ///< of the bootstrap: intervals are reproducible
};

struct IndexEstimate {
  double value = 0.0;
  double low = 0.0;  ///< bootstrap percentile interval
  double high = 0.0;
};

struct SobolIndices {
  std::vector<std::string> factors{};
  std::vector<IndexEstimate> first_order{};  ///< Saltelli (2010)
  std::vector<IndexEstimate> total{};        ///< Jansen (1999)
  double variance = 0.0;                     ///< of the response over the factor space
  Eigen::Index evaluations = 0;
};

/// Sobol' indices of f with the factors uniform on the unit cube (so log-uniform on log scales),
/// from A and B matrices taken from one 2d-dimensional Sobol' sequence. Throws
/// std::invalid_argument for more than 20 factors, fewer than 2 base samples, or a function that
/// is constant over the space.
SobolIndices sobol_indices(const BatchFunction& f, const FactorSpace& space,
                           const SobolSettings& settings = {});

}  // namespace dmls::optimizer
