#include "optimizer/latin_hypercube.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace dmls::optimizer {

Eigen::MatrixXd latin_hypercube(Eigen::Index n, Eigen::Index d, unsigned long seed) {
  if (n < 1 || d < 1) throw std::invalid_argument("a Latin hypercube needs n >= 1 and d >= 1");
  const std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                              &gsl_rng_free);
  if (!rng) throw std::bad_alloc();
  gsl_rng_set(rng.get(), seed);
  Eigen::MatrixXd points(n, d);
  std::vector<double> strata(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < d; ++j) {
    std::iota(strata.begin(), strata.end(), 0.0);
    gsl_ran_shuffle(rng.get(), strata.data(), strata.size(), sizeof(double));
    for (Eigen::Index i = 0; i < n; ++i) {
      points(i, j) = (strata[static_cast<std::size_t>(i)] + gsl_rng_uniform(rng.get())) /
                     static_cast<double>(n);
    }
  }
  return points;
}

}  // namespace dmls::optimizer
