#include "optimizer/cross_validation.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmls::optimizer {
namespace {

/// fold[i] is the fold of point i: a shuffled round-robin, so fold sizes differ by at most one.
std::vector<int> assign_folds(Eigen::Index n, int folds, unsigned long seed) {
  std::vector<int> fold(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < fold.size(); ++i) fold[i] = static_cast<int>(i) % folds;
  const std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                              &gsl_rng_free);
  if (!rng) throw std::bad_alloc();
  gsl_rng_set(rng.get(), seed);
  gsl_ran_shuffle(rng.get(), fold.data(), fold.size(), sizeof(int));
  return fold;
}

std::unique_ptr<Surrogate> fit_fold(const TrainingData& data, const SurrogateFactory& fit,
                                    const std::vector<Eigen::Index>& rows, int fold) {
  try {
    return fit(data.subset(rows));
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("cross-validation fold " + std::to_string(fold + 1) +
                                " (fitted without its points): " + error.what() +
                                "; use fewer folds");
  }
}

}  // namespace

Validation k_fold(const TrainingData& data, const SurrogateFactory& fit, int folds,
                  unsigned long seed) {
  const Eigen::Index n = data.size();
  if (folds < 2 || folds > n) {
    throw std::invalid_argument("k-fold cross-validation needs 2 to " + std::to_string(n) +
                                " folds for " + std::to_string(n) + " points, not " +
                                std::to_string(folds));
  }
  const std::vector<int> fold = assign_folds(n, folds, seed);
  Eigen::VectorXd prediction(n);
  Eigen::VectorXd sd(n);
  for (int f = 0; f < folds; ++f) {
    std::vector<Eigen::Index> train;
    std::vector<Eigen::Index> test;
    for (Eigen::Index i = 0; i < n; ++i)
      (fold[static_cast<std::size_t>(i)] == f ? test : train).push_back(i);
    const std::unique_ptr<Surrogate> model = fit_fold(data, fit, train, f);
    const Prediction p = model->predict(data.subset(test).x());
    for (std::size_t k = 0; k < test.size(); ++k) {
      const auto j = static_cast<Eigen::Index>(k);
      prediction(test[k]) = p.mean(j);
      sd(test[k]) = std::sqrt(p.sd(j) * p.sd(j) + p.noise_variance);
    }
  }
  return validation_of(data.y(), std::move(prediction), std::move(sd));
}

}  // namespace dmls::optimizer
