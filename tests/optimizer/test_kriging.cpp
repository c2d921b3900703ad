// Tests of kriging (optimizer/kriging.hpp, optimizer/kriging_fit.hpp): interpolation, Dubrule's
// leave-one-out against brute force, the universal-kriging variance, and accuracy on the
// Forrester and Branin functions.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "optimizer/kriging_fit.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

KrigingHyperparameters fixed_hyperparameters(Eigen::Index d, double length_scale, double nugget) {
  return {Eigen::VectorXd::Constant(d, length_scale), nugget, 2.0};
}

double rmse_on_grid(const Surrogate& model, double (*f)(const Eigen::VectorXd&),
                    const FactorSpace& space) {
  const Eigen::MatrixXd test = t::grid(space, space.dimension() == 1 ? 201 : 41);
  return std::sqrt((model.mean(test) - t::evaluate(f, test)).squaredNorm() /
                   static_cast<double>(test.rows()));
}

TEST(Kriging, InterpolatesItsData) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 20, 5);
  for (const KernelKind kernel : {KernelKind::matern52, KernelKind::squared_exponential}) {
    const std::unique_ptr<Kriging> model = fit_kriging(data, {{kernel}});
    const Prediction p = model->predict(data.x());
    const double range = data.y().maxCoeff() - data.y().minCoeff();
    for (Eigen::Index i = 0; i < data.size(); ++i) {
      EXPECT_NEAR(p.mean(i), data.y()(i), 1e-7 * range) << to_string(kernel) << " point " << i;
      EXPECT_LT(p.sd(i), 1e-3 * range) << to_string(kernel) << " point " << i;
    }
    EXPECT_EQ(p.noise_variance, 0.0);
  }
}

// Dubrule (1983): the closed form equals predicting each point from a model conditioned on the
// others with the same hyperparameters, the trend re-estimated by GLS.
TEST(Kriging, ClosedFormLooEqualsBruteForce) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 15, 9);
  for (const KernelKind kernel : {KernelKind::matern52, KernelKind::squared_exponential}) {
    for (const PolynomialDegree trend : {PolynomialDegree::constant, PolynomialDegree::linear}) {
      for (const double nugget : {0.0, 1e-3}) {
        SCOPED_TRACE(to_string(kernel) + ", " + to_string(trend) + ", nugget " +
                     std::to_string(nugget));
        const Kriging model(data, {kernel, trend}, fixed_hyperparameters(2, 0.3, nugget));
        ASSERT_EQ(model.jitter(), 0.0);
        for (Eigen::Index i = 0; i < data.size(); ++i) {
          std::vector<Eigen::Index> others;
          for (Eigen::Index j = 0; j < data.size(); ++j)
            if (j != i) others.push_back(j);
          const std::unique_ptr<Surrogate> without = model.refit(data.subset(others));
          const Prediction p = without->predict(data.x().row(i));
          EXPECT_NEAR(model.leave_one_out().prediction(i), p.mean(0), 1e-8) << i;
          EXPECT_NEAR(model.leave_one_out().sd(i), std::sqrt(p.sd(0) * p.sd(0) + p.noise_variance),
                      1e-8)
              << i;
        }
      }
    }
  }
}

// Points far apart relative to the length-scale are uncorrelated (R = I), so a constant-trend
// kriging predictor away from them is the sample mean with variance sigma^2 (1 + 1/n): the
// process variance plus the variance of the estimated trend.
TEST(Kriging, VarianceIncludesTheTrendUncertainty) {
  const FactorSpace space({{"x", {0.0, 1.0, false}}});
  Eigen::MatrixXd x(5, 1);
  x << 0.0, 0.25, 0.5, 0.75, 1.0;
  Eigen::VectorXd y(5);
  y << 1.0, 4.0, 2.0, 8.0, 5.0;
  const Kriging model(TrainingData(space, x, y), {},
                      {Eigen::VectorXd::Constant(1, 1e-3), 0.0, 3.0});
  const Prediction p = model.predict(Eigen::MatrixXd::Constant(1, 1, 0.125));
  EXPECT_NEAR(p.mean(0), 4.0, 1e-12);
  EXPECT_NEAR(p.sd(0), std::sqrt(3.0 * (1.0 + 1.0 / 5.0)), 1e-12);
  // With R = I the standardised responses' profile variance is 1 and log det R = 0.
  EXPECT_NEAR(model.log_likelihood(), -2.5 * (std::log(2.0 * std::numbers::pi) + 1.0), 1e-12);
}

// Bounds: a 20-point LHS resolves Forrester to an RMSE below 0.2 (range about 22) and Branin to
// below 5% of its range (about 305) on a fine test grid.
TEST(Kriging, ForresterPredictionErrorIsSmall) {
  const FactorSpace space = t::forrester_space();
  const std::unique_ptr<Kriging> model = fit_kriging(t::lhs_data(t::forrester, space, 20, 2));
  EXPECT_LT(rmse_on_grid(*model, t::forrester, space), 0.2);
}

TEST(Kriging, BraninPredictionErrorIsSmall) {
  const FactorSpace space = t::branin_space();
  const TrainingData data = t::lhs_data(t::branin, space, 20, 2);
  const Eigen::VectorXd truth = t::evaluate(t::branin, t::grid(space, 41));
  const double range = truth.maxCoeff() - truth.minCoeff();
  for (const KernelKind kernel : {KernelKind::matern52, KernelKind::squared_exponential}) {
    const std::unique_ptr<Kriging> model = fit_kriging(data, {{kernel}});
    EXPECT_LT(rmse_on_grid(*model, t::branin, space), 0.05 * range) << to_string(kernel);
  }
}

TEST(Kriging, NuggetEstimatesTheNoise) {
  // Forrester plus alternating noise of sd 0.5: the estimated noise variance is near 0.25.
  const FactorSpace space = t::forrester_space();
  const TrainingData clean = t::lhs_data(t::forrester, space, 40, 3);
  Eigen::VectorXd noisy = clean.y();
  for (Eigen::Index i = 0; i < noisy.size(); ++i) noisy(i) += i % 2 == 0 ? 0.5 : -0.5;
  KrigingOptions options;
  options.estimate_nugget = true;
  const std::unique_ptr<Kriging> model =
      fit_kriging(TrainingData(space, clean.x(), noisy), options);
  const Prediction p = model->predict(clean.x());
  EXPECT_DOUBLE_EQ(p.noise_variance,
                   model->hyperparameters().nugget * model->hyperparameters().process_variance);
  EXPECT_GT(p.noise_variance, 0.25 / 3.0);
  EXPECT_LT(p.noise_variance, 0.25 * 3.0);
  EXPECT_LT(rmse_on_grid(*model, t::forrester, space), 0.5);
}

TEST(Kriging, TooFewPointsThrow) {
  const FactorSpace space = t::branin_space();
  const TrainingData data = t::lhs_data(t::branin, space, 4, 1);
  KrigingOptions linear_trend;
  linear_trend.form.trend = PolynomialDegree::linear;
  try {
    fit_kriging(data, linear_trend);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("needs at least 5 points"), std::string::npos) << message;
  }
}

TEST(Kriging, BadHyperparametersThrow) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 10, 1);
  EXPECT_THROW(Kriging(data, {}, fixed_hyperparameters(3, 0.3, 0.0)), std::invalid_argument);
  EXPECT_THROW(Kriging(data, {}, fixed_hyperparameters(2, -0.3, 0.0)), std::invalid_argument);
  EXPECT_THROW(Kriging(data, {}, fixed_hyperparameters(2, 0.3, -1.0)), std::invalid_argument);
}

TEST(Kriging, RepeatedPointsAreHandledByJitter) {
  const FactorSpace space = t::forrester_space();
  const TrainingData data = t::lhs_data(t::forrester, space, 8, 4);
  const TrainingData doubled = data.with(data.x().topRows(1), data.y().head(1));
  const Kriging model(doubled, {}, fixed_hyperparameters(1, 0.2, 0.0));
  EXPECT_GT(model.jitter(), 0.0);
  EXPECT_NEAR(model.mean(data.x().topRows(1))(0), data.y()(0), 1e-4);
}

}  // namespace
