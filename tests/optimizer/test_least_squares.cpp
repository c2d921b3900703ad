// Tests of weighted non-linear least squares (optimizer/least_squares.hpp): the closed-form
// weighted OLS fit and covariance, exact recovery of a non-linear model, the multistart against a
// wrong basin, rank deficiency, bounds, reproducibility and refusals.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "optimizer/least_squares.hpp"

namespace {

using namespace dmls::optimizer;

/// A straight line y = a + b x with heteroscedastic uncertainties, of very different magnitudes
/// (a temperature of about 1700 K, a slope of about 3e-5 K per unit of x ~ 1e7): the fit must not
/// care about the parameters' scales.
struct LineData {
  Eigen::VectorXd x{Eigen::VectorXd::LinSpaced(12, 0.0, 1e7)};
  Eigen::VectorXd u{Eigen::VectorXd::LinSpaced(12, 5.0, 60.0)};
  Eigen::VectorXd y{12};
  LineData() {
    // Scattered deterministically around 1700 + 3e-5 x.
    const double scatter[12] = {0.3, -1.1, 0.8, 1.6, -0.4, -2.0, 0.9, 0.1, -0.7, 1.2, -1.5, 0.5};
    for (Eigen::Index i = 0; i < 12; ++i) y(i) = 1700.0 + 3e-5 * x(i) + scatter[i] * u(i);
  }
  Eigen::VectorXd residuals(const Eigen::VectorXd& theta) const {
    return ((theta(0) + theta(1) * x.array() - y.array()) / u.array()).matrix();
  }
};

TEST(LeastSquares, LinearModelEqualsClosedFormWeightedOls) {
  const LineData data;
  const LeastSquaresFit fit =
      weighted_least_squares([&](const Eigen::VectorXd& t) { return data.residuals(t); },
                             Eigen::Vector2d(1000.0, 0.0), Eigen::Vector2d(2500.0, 1e-4));

  // theta = (XᵀWX)⁻¹ XᵀWy, covariance (XᵀWX)⁻¹, W = diag(1/u²).
  Eigen::MatrixXd design(12, 2);
  design.col(0).setOnes();
  design.col(1) = data.x;
  const Eigen::VectorXd w = data.u.array().square().inverse();
  const Eigen::MatrixXd normal = design.transpose() * w.asDiagonal() * design;
  const Eigen::MatrixXd covariance = normal.inverse();
  const Eigen::VectorXd theta = covariance * design.transpose() * w.asDiagonal() * data.y;

  for (Eigen::Index j = 0; j < 2; ++j) {
    EXPECT_NEAR(fit.theta(j), theta(j), 1e-6 * std::abs(theta(j))) << j;
    EXPECT_NEAR(fit.sd(j), std::sqrt(covariance(j, j)), 1e-6 * std::sqrt(covariance(j, j))) << j;
    for (Eigen::Index k = 0; k < 2; ++k) {
      EXPECT_NEAR(fit.covariance(j, k), covariance(j, k),
                  1e-6 * std::sqrt(covariance(j, j) * covariance(k, k)))
          << j << k;
    }
  }
  const double chi2 = data.residuals(theta).squaredNorm();
  EXPECT_NEAR(fit.chi2, chi2, 1e-9 * chi2);
  EXPECT_EQ(fit.dof, 10);
  EXPECT_EQ(fit.rank, 2);
  EXPECT_EQ(fit.unidentified_directions.cols(), 0);
  EXPECT_NEAR(fit.correlation(0, 1),
              covariance(0, 1) / std::sqrt(covariance(0, 0) * covariance(1, 1)), 1e-6);
  ASSERT_EQ(fit.scaled_covariance.rows(), 2);
  EXPECT_NEAR(fit.scaled_covariance(1, 1), covariance(1, 1) * chi2 / 10.0,
              1e-6 * covariance(1, 1) * chi2 / 10.0);
  EXPECT_NEAR(fit.scaled_sd(0), fit.sd(0) * std::sqrt(chi2 / 10.0), 1e-6 * fit.sd(0));
  // The Jacobian of a linear model is its design matrix over u.
  EXPECT_NEAR(fit.jacobian(3, 1), data.x(3) / data.u(3), 1e-6 * data.x(3) / data.u(3));
  EXPECT_EQ(fit.start_chi2.size(), 8u);
  for (const BoundStatus b : fit.bound_status) EXPECT_EQ(b, BoundStatus::interior);
}

/// y = A exp(-k t) at t = 0, 0.5, ..., 5 with u = 0.05.
Eigen::VectorXd decay_residuals(const Eigen::VectorXd& theta, const Eigen::VectorXd& y) {
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(y.size(), 0.0, 5.0);
  return ((theta(0) * (-theta(1) * t).exp() - y.array()) / 0.05).matrix();
}

TEST(LeastSquares, ExponentialDecayRecoveredExactlyFromNoiseFreeData) {
  const Eigen::Vector2d truth(2.5, 0.7);
  const Eigen::VectorXd y =
      (truth(0) * (-truth(1) * Eigen::ArrayXd::LinSpaced(11, 0.0, 5.0)).exp()).matrix();
  const LeastSquaresFit fit =
      weighted_least_squares([&](const Eigen::VectorXd& t) { return decay_residuals(t, y); },
                             Eigen::Vector2d(0.5, 0.05), Eigen::Vector2d(5.0, 3.0));
  EXPECT_NEAR(fit.theta(0), truth(0), 1e-8);
  EXPECT_NEAR(fit.theta(1), truth(1), 1e-8);
  EXPECT_LT(fit.chi2, 1e-12);
  EXPECT_EQ(fit.rank, 2);
  EXPECT_GT(fit.evaluations, 8);
}

/// One parameter on [0, 1], chi² = 1.2 - 0.5 exp(-((θ - 0.55) / 0.1)²) - exp(-((θ - 0.1) / 0.05)²):
/// a broad basin at 0.55 around the centre (chi² ≈ 0.7) and the global minimum at 0.1 (≈ 0.2).
Eigen::VectorXd two_basins(const Eigen::VectorXd& theta) {
  const double a = (theta(0) - 0.55) / 0.1;
  const double b = (theta(0) - 0.1) / 0.05;
  return Eigen::VectorXd::Constant(1, std::sqrt(1.2 - 0.5 * std::exp(-a * a) - std::exp(-b * b)));
}

TEST(LeastSquares, MultistartFindsTheBasinTheCentreStartMisses) {
  const Eigen::VectorXd lower = Eigen::VectorXd::Zero(1);
  const Eigen::VectorXd upper = Eigen::VectorXd::Ones(1);
  LeastSquaresOptions centre_only;
  centre_only.starts = 1;
  const LeastSquaresFit local = weighted_least_squares(two_basins, lower, upper, centre_only);
  EXPECT_NEAR(local.theta(0), 0.55, 0.01);
  EXPECT_NEAR(local.chi2, 0.7, 0.01);

  const LeastSquaresFit global = weighted_least_squares(two_basins, lower, upper);
  EXPECT_NEAR(global.theta(0), 0.1, 1e-4);
  EXPECT_NEAR(global.chi2, 0.2, 1e-6);
  ASSERT_EQ(global.start_chi2.size(), 8u);
  EXPECT_NEAR(global.start_chi2[0], local.chi2, 1e-9);  // the first start is the centre
  EXPECT_EQ(global.dof, 0);
  EXPECT_EQ(global.scaled_covariance.size(), 0);  // no misfit to scale by
}

// a and b enter only as a + b: the data fix the sum, not the difference.
TEST(LeastSquares, ParametersEnteringOnlyAsASumHaveRankOne) {
  const Eigen::ArrayXd x = Eigen::ArrayXd::LinSpaced(8, 0.1, 2.0);
  const auto residuals = [&](const Eigen::VectorXd& t) {
    return (((t(0) + t(1)) * x - 1.3 * x) / 0.1).matrix().eval();
  };
  const LeastSquaresFit fit =
      weighted_least_squares(residuals, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(2.0, 2.0));
  EXPECT_EQ(fit.rank, 1);
  EXPECT_NEAR(fit.theta.sum(), 1.3, 1e-8);
  ASSERT_EQ(fit.unidentified_directions.cols(), 1);
  // Equal widths: the unit-cube direction of a - b.
  EXPECT_NEAR(std::abs(fit.unidentified_directions(0, 0)), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(fit.unidentified_directions(0, 0) + fit.unidentified_directions(1, 0), 0.0, 1e-6);
  EXPECT_TRUE(fit.covariance.allFinite());
  // The pseudo-inverse keeps the determined sum's variance: Var(a + b) = 1 / Σ (x / u)².
  const double sum_variance = fit.covariance.sum();
  EXPECT_NEAR(sum_variance, 1.0 / (x / 0.1).square().sum(), 1e-6 * sum_variance);
}

TEST(LeastSquares, ReportsAParameterOnItsBound) {
  const LineData data;
  // The slope's box stops below the data's 3e-5.
  const LeastSquaresFit fit =
      weighted_least_squares([&](const Eigen::VectorXd& t) { return data.residuals(t); },
                             Eigen::Vector2d(1000.0, 0.0), Eigen::Vector2d(2500.0, 2e-5));
  ASSERT_EQ(fit.bound_status.size(), 2u);
  EXPECT_EQ(fit.bound_status[0], BoundStatus::interior);
  EXPECT_EQ(fit.bound_status[1], BoundStatus::upper);
  EXPECT_DOUBLE_EQ(fit.theta(1), 2e-5);
  // The one-sided difference at the bound still gives the slope's column.
  EXPECT_NEAR(fit.jacobian(5, 1), data.x(5) / data.u(5), 1e-6 * data.x(5) / data.u(5));
}

TEST(LeastSquares, SameSeedSameFitAndTheSeedMovesTheStarts) {
  const Eigen::VectorXd y = (2.0 * (-0.4 * Eigen::ArrayXd::LinSpaced(11, 0.0, 5.0)).exp()).matrix();
  const auto residuals = [&](const Eigen::VectorXd& t) { return decay_residuals(t, y); };
  LeastSquaresOptions options;
  options.seed = 7;
  const LeastSquaresFit a = weighted_least_squares(residuals, Eigen::Vector2d(0.5, 0.05),
                                                   Eigen::Vector2d(5.0, 3.0), options);
  const LeastSquaresFit b = weighted_least_squares(residuals, Eigen::Vector2d(0.5, 0.05),
                                                   Eigen::Vector2d(5.0, 3.0), options);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.start_chi2, b.start_chi2);
  EXPECT_EQ(a.evaluations, b.evaluations);
  options.seed = 8;
  const LeastSquaresFit c = weighted_least_squares(residuals, Eigen::Vector2d(0.5, 0.05),
                                                   Eigen::Vector2d(5.0, 3.0), options);
  EXPECT_NE(a.evaluations, c.evaluations);  // other starts, other paths
}

TEST(LeastSquares, RefusesBadInput) {
  const auto two = [](const Eigen::VectorXd& t) { return t.eval(); };
  const Eigen::Vector2d lower(0.0, 0.0);
  const Eigen::Vector2d upper(1.0, 1.0);
  EXPECT_THROW(weighted_least_squares(two, Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 1.0)),
               std::invalid_argument);
  EXPECT_THROW(weighted_least_squares(two, lower, Eigen::Vector3d(1.0, 1.0, 1.0)),
               std::invalid_argument);
  EXPECT_THROW(weighted_least_squares(
                   two, Eigen::Vector2d(0.0, -std::numeric_limits<double>::infinity()), upper),
               std::invalid_argument);
  EXPECT_THROW(weighted_least_squares(ResidualFunction{}, lower, upper), std::invalid_argument);
  for (const auto& change : std::vector<void (*)(LeastSquaresOptions&)>{
           [](LeastSquaresOptions& o) { o.starts = 0; },
           [](LeastSquaresOptions& o) { o.evaluations_per_start = 0; },
           [](LeastSquaresOptions& o) { o.relative_step = 0.0; },
           [](LeastSquaresOptions& o) { o.relative_step = 0.5; },
           [](LeastSquaresOptions& o) { o.rank_tolerance = 0.0; },
           [](LeastSquaresOptions& o) { o.algorithm = "GN_DIRECT_L"; },
           [](LeastSquaresOptions& o) { o.algorithm = "LN_NO_SUCH"; }}) {
    LeastSquaresOptions options;
    change(options);
    EXPECT_THROW(weighted_least_squares(two, lower, upper, options), std::invalid_argument);
  }
  // The number of residuals may not change, nor may they stop being finite.
  int calls = 0;
  const auto shrinking = [&](const Eigen::VectorXd& t) {
    return ++calls > 3 ? Eigen::VectorXd(t.head(1)) : Eigen::VectorXd(t);
  };
  EXPECT_THROW(weighted_least_squares(shrinking, lower, upper), std::invalid_argument);
  const auto empty = [](const Eigen::VectorXd&) { return Eigen::VectorXd(); };
  EXPECT_THROW(weighted_least_squares(empty, lower, upper), std::invalid_argument);
  const auto not_finite = [](const Eigen::VectorXd& t) {
    return Eigen::VectorXd::Constant(2, t(0) > 0.7 ? std::nan("") : t(0));
  };
  EXPECT_THROW(weighted_least_squares(not_finite, lower, upper), std::domain_error);
}

}  // namespace
