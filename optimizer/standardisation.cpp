#include "optimizer/standardisation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dmls::optimizer {

Standardisation Standardisation::of(const Eigen::VectorXd& y) {
  const double mean = y.mean();
  const double spread = y.maxCoeff() - y.minCoeff();
  // Differences at rounding level are no signal either.
  if (!(spread > 1e-12 * y.cwiseAbs().maxCoeff())) {
    std::ostringstream message;
    message << "the response is constant (every value is " << mean
            << "): there is nothing to fit; check that the response varies with the factors, "
               "or leave it out";
    throw std::invalid_argument(message.str());
  }
  const double sd = std::sqrt((y.array() - mean).square().sum() / static_cast<double>(y.size()));
  return {mean, sd};
}

}  // namespace dmls::optimizer
