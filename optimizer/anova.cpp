#include "optimizer/anova.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dmls::optimizer {
namespace {

void check(const Eigen::VectorXd& means, const Eigen::VectorXd& variances,
           const Eigen::VectorXd& counts) {
  if (variances.size() != means.size() || counts.size() != means.size()) {
    throw std::invalid_argument("ANOVA needs one mean, one variance and one count per point: got " +
                                std::to_string(means.size()) + ", " +
                                std::to_string(variances.size()) + " and " +
                                std::to_string(counts.size()));
  }
  if (means.size() < 2) throw std::invalid_argument("ANOVA needs at least 2 points to compare");
  if (!means.allFinite() || !variances.allFinite() || !counts.allFinite() ||
      (variances.array() < 0.0).any() || (counts.array() < 1.0).any()) {
    throw std::invalid_argument(
        "ANOVA needs finite means, finite variances >= 0 and run counts >= 1");
  }
  if (!(counts.sum() > static_cast<double>(means.size()))) {
    throw std::invalid_argument(
        "ANOVA needs replicates: with one run per point there is no within-point variance");
  }
}

}  // namespace

AnovaTest one_way_anova(const Eigen::VectorXd& means, const Eigen::VectorXd& variances,
                        const Eigen::VectorXd& counts) {
  check(means, variances, counts);
  const double runs = counts.sum();
  const double grand_mean = counts.dot(means) / runs;
  const double between = counts.dot((means.array() - grand_mean).square().matrix());
  const double within = (counts.array() - 1.0).matrix().dot(variances);
  AnovaTest test;
  test.between_dof = static_cast<double>(means.size() - 1);
  test.within_dof = runs - static_cast<double>(means.size());
  if (!(within > 0.0)) {
    if (!(between > 0.0)) {
      throw std::invalid_argument("ANOVA needs variation: every run of every point is the same");
    }
    test.f = std::numeric_limits<double>::infinity();
    test.p_value = 0.0;
    return test;
  }
  test.f = (between / test.between_dof) / (within / test.within_dof);
  test.p_value = gsl_cdf_fdist_Q(test.f, test.between_dof, test.within_dof);
  return test;
}

AnovaTest one_way_anova(const TrainingData& data) {
  if (!data.has_noise()) {
    throw std::invalid_argument("ANOVA needs the runs' noise: these data have none recorded");
  }
  const Eigen::VectorXd variances = data.replicates().cwiseProduct(data.noise_variance());
  return one_way_anova(data.y(), variances, data.replicates());
}

}  // namespace dmls::optimizer
