#include "optimizer/sobol_sequence.hpp"

#include <gsl/gsl_qrng.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmls::optimizer {

Eigen::MatrixXd sobol_sequence(Eigen::Index n, Eigen::Index d) {
  const auto max_dimension = static_cast<Eigen::Index>(gsl_qrng_sobol->max_dimension);
  if (d < 1 || d > max_dimension) {
    throw std::invalid_argument("a Sobol' sequence has 1 to " + std::to_string(max_dimension) +
                                " dimensions, not " + std::to_string(d));
  }
  const std::unique_ptr<gsl_qrng, decltype(&gsl_qrng_free)> generator(
      gsl_qrng_alloc(gsl_qrng_sobol, static_cast<unsigned>(d)), &gsl_qrng_free);
  if (!generator) throw std::bad_alloc();
  Eigen::MatrixXd points(n, d);
  std::vector<double> point(static_cast<std::size_t>(d));
  for (Eigen::Index i = 0; i < n; ++i) {
    gsl_qrng_get(generator.get(), point.data());
    for (Eigen::Index j = 0; j < d; ++j) points(i, j) = point[static_cast<std::size_t>(j)];
  }
  return points;
}

}  // namespace dmls::optimizer
