#include "optimizer/expected_improvement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dmls::optimizer {
namespace {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

double normal_pdf(double z) {
  return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}

}  // namespace

double expected_improvement(double mean, double sd, double best) {
  const double gain = best - mean;
  if (!(sd > 0.0)) return std::max(gain, 0.0);
  const double z = gain / sd;
  return gain * normal_cdf(z) + sd * normal_pdf(z);
}

double augmented_expected_improvement(double mean, double sd, double effective_best,
                                      double noise_sd) {
  const double improvement = expected_improvement(mean, sd, effective_best);
  if (!(noise_sd > 0.0)) return improvement;
  return improvement * (1.0 - noise_sd / std::hypot(sd, noise_sd));
}

double probability_of_feasibility(double mean, double sd, Relation relation, double limit) {
  const double margin = relation == Relation::at_most ? limit - mean : mean - limit;
  if (!(sd > 0.0)) return margin >= 0.0 ? 1.0 : 0.0;
  return normal_cdf(margin / sd);
}

}  // namespace dmls::optimizer
