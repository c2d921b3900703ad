// Tests of kriging with noise (optimizer/kriging.hpp, optimizer/kriging_fit.hpp): stochastic
// kriging's leave-one-out against brute force, the nugget's estimate of homoscedastic noise, and
// the optimum of the fitted mean on a noisy quadratic.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "optimizer/kriging_fit.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

/// Noise of very different size at each point (variances 0.02 to 2.0 against a process variance
/// of 2), so that using the wrong point's noise would show.
TrainingData heteroscedastic_branin() {
  const TrainingData clean = t::lhs_data(t::branin, t::branin_space(), 15, 9);
  Eigen::VectorXd noise(clean.size());
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise(i) = 0.02 * std::pow(1.4, double(i));
  return TrainingData(clean.space(), clean.x(), clean.y(), noise,
                      Eigen::VectorXd::Constant(clean.size(), 3.0));
}

// Dubrule's closed form with the noisy covariance equals predicting each held-out noisy
// observation from a model conditioned on the others with the same hyperparameters: the mean,
// and the sd of the noise-free prediction combined with the held-out point's own noise.
TEST(StochasticKriging, ClosedFormLooEqualsBruteForce) {
  const TrainingData data = heteroscedastic_branin();
  for (const PolynomialDegree trend : {PolynomialDegree::constant, PolynomialDegree::linear}) {
    for (const double nugget : {0.0, 1e-3}) {
      SCOPED_TRACE(to_string(trend) + ", nugget " + std::to_string(nugget));
      const Kriging model(data, {KernelKind::matern52, trend},
                          {Eigen::Vector2d(0.3, 0.4), nugget, 2.0});
      ASSERT_EQ(model.jitter(), 0.0);
      for (Eigen::Index i = 0; i < data.size(); ++i) {
        std::vector<Eigen::Index> others;
        for (Eigen::Index j = 0; j < data.size(); ++j)
          if (j != i) others.push_back(j);
        const std::unique_ptr<Surrogate> without = model.refit(data.subset(others));
        const Prediction p = without->predict(data.x().row(i));
        const double observation_variance =
            p.sd(0) * p.sd(0) + data.noise_variance()(i) + 2.0 * nugget;
        EXPECT_NEAR(model.leave_one_out().prediction(i), p.mean(0), 1e-8) << i;
        EXPECT_NEAR(model.leave_one_out().sd(i), std::sqrt(observation_variance), 1e-8) << i;
      }
    }
  }
}

// The known noise smooths: the mean no longer passes through the noisy means, the per-run noise
// is the pooled one, and the name says so.
TEST(StochasticKriging, SmoothsByTheKnownNoise) {
  const FactorSpace space = t::forrester_space();
  const TrainingData data =
      t::replicated_data(t::forrester, space, t::lhs_points(space, 10, 3), 8, 0.5, 11);
  const std::unique_ptr<Kriging> model = fit_kriging(data);
  EXPECT_EQ(model->name(), "kriging (matern52, constant trend, replicate noise)");
  const Prediction p = model->predict(data.x());
  EXPECT_GT((p.mean - data.y()).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_DOUBLE_EQ(p.noise_variance, data.pooled_run_variance());
  // The sd of the mean at a training point is at most that of the observed mean there.
  for (Eigen::Index i = 0; i < data.size(); ++i) {
    EXPECT_LE(p.sd(i), std::sqrt(data.noise_variance()(i)) * (1.0 + 1e-9)) << i;
  }
}

// 40 single runs of Forrester plus N(0, 0.5²), no replicates: the nugget's noise sd is within
// 35 % of 0.5.
TEST(StochasticKriging, NuggetRecoversHomoscedasticNoise) {
  const FactorSpace space = t::forrester_space();
  const Eigen::MatrixXd x = t::lhs_points(space, 40, 3);
  const double sigma = 0.5;
  const TrainingData data(space, x, t::noisy_runs(t::forrester, x, 1, sigma, 5).col(0));
  KrigingOptions options;
  options.estimate_nugget = true;
  const std::unique_ptr<Kriging> model = fit_kriging(data, options);
  const double estimate = std::sqrt(model->predict(x.topRows(1)).noise_variance);
  EXPECT_NEAR(estimate, sigma, 0.35 * sigma);
  EXPECT_EQ(model->name(), "kriging (matern52, constant trend, nugget)");
  RecordProperty("nugget_noise_sd", std::to_string(estimate));
}

double quadratic_bowl(const Eigen::VectorXd& x) {
  return 4.0 * (x(0) - 0.3) * (x(0) - 0.3);
}

// 4 (x - 0.3)² on [0, 1] measured at 0.05, 0.15, ..., 0.95 with 8 runs of sd 0.15 each: no point
// lies within 0.05 of the minimum at 0.3, so the best observation is at least 0.05 off, and which
// neighbour wins is luck (their true values are equal; a mean's noise sd is 0.053). One noisy
// campaign proves little either way, so 20 are run (seeds 1-20): the fitted mean's minimum (on a
// grid of 2001 points) must be closer to 0.3 than the best observation in at least 15, and its
// median distance below 0.035. (Observed: 18 of 20, median 0.029; a 10-point design pins the
// optimum down only so far.)
TEST(StochasticKriging, OptimumOfTheMeanBeatsTheBestObservation) {
  const FactorSpace space = t::forrester_space();
  Eigen::MatrixXd x(10, 1);
  for (Eigen::Index i = 0; i < 10; ++i) x(i, 0) = 0.05 + 0.1 * static_cast<double>(i);
  const Eigen::MatrixXd grid = t::grid(space, 2001);
  std::vector<double> model_errors;
  int wins = 0;
  for (unsigned long seed = 1; seed <= 20; ++seed) {
    const TrainingData data = t::replicated_data(quadratic_bowl, space, x, 8, 0.15, seed);
    Eigen::Index best_row = 0;
    data.y().minCoeff(&best_row);
    const double observed_error = std::abs(x(best_row, 0) - 0.3);
    ASSERT_GE(observed_error, 0.05 - 1e-12);
    Eigen::Index best_grid = 0;
    fit_kriging(data)->mean(grid).minCoeff(&best_grid);
    model_errors.push_back(std::abs(grid(best_grid, 0) - 0.3));
    if (model_errors.back() < observed_error) ++wins;
  }
  std::sort(model_errors.begin(), model_errors.end());
  const double median = 0.5 * (model_errors[9] + model_errors[10]);
  EXPECT_GE(wins, 15);
  EXPECT_LT(median, 0.035);
  RecordProperty("wins", wins);
  RecordProperty("median_error", std::to_string(median));
}

}  // namespace
