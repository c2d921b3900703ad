// Tests of the posterior sampler (optimizer/mcmc.hpp) and its diagnostics
// (optimizer/mcmc_diagnostics.hpp): a correlated Gaussian reproduced within its Monte Carlo error,
// a box-truncated target, the ESS and R-hat of chains with known answers, reproducibility and
// refusals. Tolerances are multiples of Monte Carlo standard errors sd / √ESS.

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "optimizer/mcmc.hpp"
#include "optimizer/mcmc_diagnostics.hpp"

namespace {

using namespace dmls::optimizer;

/// A check at 4 Monte Carlo standard errors fails by chance with probability 6e-5.
constexpr double kStandardErrors = 4.0;

/// The 2-D Gaussian of means (1, -2), sds (0.5, 2), correlation 0.8.
struct CorrelatedGaussian {
  Eigen::Vector2d mean{1.0, -2.0};
  Eigen::Matrix2d covariance;
  Eigen::Matrix2d precision;
  CorrelatedGaussian() {
    covariance << 0.25, 0.8 * 0.5 * 2.0, 0.8 * 0.5 * 2.0, 4.0;
    precision = covariance.inverse();
  }
  double operator()(const Eigen::VectorXd& x) const {
    const Eigen::Vector2d d = x - mean;
    return -0.5 * d.dot(precision * d);
  }
};

McmcOptions gaussian_options() {
  McmcOptions options;
  options.lower = Eigen::Vector2d(-5.0, -15.0);
  options.upper = Eigen::Vector2d(7.0, 11.0);
  return options;
}

/// Over-dispersed: about 3 sds from the mean on either side.
std::vector<Eigen::VectorXd> gaussian_starts() {
  return {Eigen::Vector2d(-0.5, -8.0), Eigen::Vector2d(2.5, 4.0), Eigen::Vector2d(-0.5, 4.0),
          Eigen::Vector2d(2.5, -8.0)};
}

/// A scalar of every draw as one column per chain, as the diagnostics take it.
Eigen::MatrixXd by_chain(const Eigen::VectorXd& values, const McmcResult& r) {
  return Eigen::Map<const Eigen::MatrixXd>(values.data(), r.draws_per_chain, r.chains);
}

/// The Monte Carlo standard error of the mean of a scalar of the draws.
double standard_error(const Eigen::VectorXd& values, const McmcResult& r) {
  const double sd = std::sqrt((values.array() - values.mean()).square().sum() /
                              static_cast<double>(values.size() - 1));
  return sd / std::sqrt(effective_sample_size(by_chain(values, r)));
}

TEST(Mcmc, CorrelatedGaussianWithinItsMonteCarloError) {
  const CorrelatedGaussian target;
  const McmcResult r = sample_posterior(target, gaussian_starts(), gaussian_options());
  ASSERT_EQ(r.samples.rows(), 4 * 5000);
  ASSERT_EQ(r.samples.cols(), 2);
  for (Eigen::Index j = 0; j < 2; ++j) {
    const double error = std::sqrt(target.covariance(j, j) / r.effective_sample_size(j));
    EXPECT_NEAR(r.mean(j), target.mean(j), kStandardErrors * error) << j;
    EXPECT_LT(r.r_hat(j), 1.05) << j;
    // Adaptive Metropolis in 2-D: a few thousand effective draws from 20000.
    EXPECT_GT(r.effective_sample_size(j), 1000.0) << j;
  }
  // Each covariance entry is the mean of (x_i - mu_i)(x_j - mu_j), with its own ESS.
  for (Eigen::Index i = 0; i < 2; ++i) {
    for (Eigen::Index j = i; j < 2; ++j) {
      const Eigen::VectorXd products = ((r.samples.col(i).array() - target.mean(i)) *
                                        (r.samples.col(j).array() - target.mean(j)))
                                           .matrix();
      EXPECT_NEAR(r.covariance(i, j), target.covariance(i, j),
                  kStandardErrors * standard_error(products, r))
          << i << j;
    }
  }
  EXPECT_NEAR(r.correlation(0, 1),
              r.covariance(0, 1) / std::sqrt(r.covariance(0, 0) * r.covariance(1, 1)), 1e-12);
  for (const double a : r.acceptance) {
    EXPECT_GT(a, 0.15);
    EXPECT_LT(a, 0.5);
  }
  // The adapted proposal is 2.38²/d times the target's covariance, to within the error of a
  // variance from one chain's burn-in: its 2000 states are worth about 2000 · ESS / 20000 ≈ 260
  // independent ones, a relative sd of √(2 / 260) ≈ 0.09, so 4 standard errors are 0.35 (without
  // the factor 2.38²/d the ratio would be 0.35).
  const Eigen::MatrixXd expected = 2.38 * 2.38 / 2.0 * target.covariance;
  for (const Eigen::MatrixXd& p : r.proposal_covariance) {
    for (Eigen::Index j = 0; j < 2; ++j) EXPECT_NEAR(p(j, j) / expected(j, j), 1.0, 0.35) << j;
  }
  // The stored log density is the target's at each draw.
  EXPECT_DOUBLE_EQ(r.log_density(1234), target(r.samples.row(1234).transpose()));
  // The median of a Gaussian is its mean.
  const Eigen::VectorXd median = r.quantile(0.5);
  EXPECT_NEAR(median(1), target.mean(1),
              1.253 * kStandardErrors * 2.0 / std::sqrt(r.effective_sample_size(1)));
}

// N(0, 1) truncated to [0.5, 3] in one dimension: every draw in the box, the density never asked
// outside it, and the truncated normal's mean.
TEST(Mcmc, BoxTruncatedTargetStaysInTheBox) {
  int outside_calls = 0;
  const LogDensity standard_normal = [&](const Eigen::VectorXd& x) {
    if (x(0) < 0.5 || x(0) > 3.0) ++outside_calls;
    return -0.5 * x(0) * x(0);
  };
  McmcOptions options;
  options.chains = 2;
  options.burn_in = 1000;
  options.samples = 4000;
  options.lower = Eigen::VectorXd::Constant(1, 0.5);
  options.upper = Eigen::VectorXd::Constant(1, 3.0);
  const McmcResult r = sample_posterior(
      standard_normal, {Eigen::VectorXd::Constant(1, 0.6), Eigen::VectorXd::Constant(1, 2.8)},
      options);
  EXPECT_EQ(outside_calls, 0);
  EXPECT_GE(r.samples.minCoeff(), 0.5);
  EXPECT_LE(r.samples.maxCoeff(), 3.0);
  const double mass = gsl_cdf_ugaussian_P(3.0) - gsl_cdf_ugaussian_P(0.5);
  const double mean = (gsl_ran_ugaussian_pdf(0.5) - gsl_ran_ugaussian_pdf(3.0)) / mass;
  EXPECT_NEAR(r.mean(0), mean, kStandardErrors * standard_error(r.samples.col(0), r));
  EXPECT_LT(r.r_hat(0), 1.05);
}

TEST(Mcmc, SameSeedSameDrawsAnotherSeedOthers) {
  const CorrelatedGaussian target;
  McmcOptions options = gaussian_options();
  options.burn_in = 300;
  options.samples = 500;
  options.thin = 2;
  options.seed = 11;
  const McmcResult a = sample_posterior(target, gaussian_starts(), options);
  const McmcResult b = sample_posterior(target, gaussian_starts(), options);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.acceptance, b.acceptance);
  options.seed = 12;
  const McmcResult c = sample_posterior(target, gaussian_starts(), options);
  EXPECT_NE(a.samples, c.samples);
  // Chains differ from each other: each has its own stream.
  EXPECT_NE(a.samples.row(499), a.samples.row(999));
}

TEST(Mcmc, RefusesBadOptions) {
  const CorrelatedGaussian target;
  const auto refused = [&](const McmcOptions& options, const std::vector<Eigen::VectorXd>& starts) {
    EXPECT_THROW(sample_posterior(target, starts, options), std::invalid_argument);
  };
  const std::vector<Eigen::VectorXd> starts = gaussian_starts();
  McmcOptions o = gaussian_options();
  refused(o, {starts[0], starts[1]});  // 4 chains, 2 starts
  for (const auto& change : std::vector<void (*)(McmcOptions&)>{
           [](McmcOptions& x) { x.chains = 0; }, [](McmcOptions& x) { x.samples = 0; },
           [](McmcOptions& x) { x.samples = 3; }, [](McmcOptions& x) { x.thin = 0; },
           [](McmcOptions& x) { x.burn_in = -1; },
           [](McmcOptions& x) { x.lower = Eigen::Vector3d::Zero(); },
           [](McmcOptions& x) { x.upper = Eigen::VectorXd(); },
           [](McmcOptions& x) { x.lower = Eigen::Vector2d(8.0, -15.0); },
           [](McmcOptions& x) { x.initial_covariance = Eigen::Matrix3d::Identity(); },
           [](McmcOptions& x) { x.initial_covariance = Eigen::Matrix2d::Zero(); },
           [](McmcOptions& x) {
             x.initial_covariance = Eigen::Matrix2d{{1.0, 0.5}, {0.0, 1.0}};
           },
           [](McmcOptions& x) {
             x.lower = Eigen::VectorXd();
             x.upper = Eigen::VectorXd();
           }}) {
    McmcOptions bad = gaussian_options();
    change(bad);
    refused(bad, starts);
  }
  refused(o, {starts[0], starts[1], starts[2], Eigen::Vector3d::Zero()});     // dimensions differ
  refused(o, {starts[0], starts[1], starts[2], Eigen::Vector2d(10.0, 0.0)});  // outside the box
  const LogDensity half_plane = [&](const Eigen::VectorXd& x) {
    return x(0) < 0.0 ? -std::numeric_limits<double>::infinity() : target(x);
  };
  EXPECT_THROW(sample_posterior(half_plane, starts, o),
               std::invalid_argument);  // starts[0] has x < 0
  EXPECT_THROW(sample_posterior(LogDensity{}, starts, o), std::invalid_argument);
  // Burn-in 0 is allowed: the initial proposal throughout.
  o.burn_in = 0;
  o.samples = 10;
  EXPECT_NO_THROW(sample_posterior(target, starts, o));
}

TEST(Mcmc, QuantilesInterpolateTheOrderStatistics) {
  McmcResult r;
  r.samples = Eigen::VectorXd::LinSpaced(11, 10.0, 0.0);  // 10, 9, ..., 0: sorted first
  EXPECT_DOUBLE_EQ(r.quantile(0.25)(0), 2.5);
  EXPECT_DOUBLE_EQ(r.quantile(0.0)(0), 0.0);
  EXPECT_DOUBLE_EQ(r.quantile(1.0)(0), 10.0);
  EXPECT_THROW(r.quantile(1.5), std::invalid_argument);
  EXPECT_THROW(McmcResult{}.quantile(0.5), std::invalid_argument);
}

/// `chains` AR(1) chains x_t = phi x_{t-1} + e_t, each started from its stationary N(0, 1) law,
/// plus `offset` times the chain's index.
Eigen::MatrixXd ar1_chains(int length, int chains, double phi, double offset, unsigned long seed) {
  const std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                         gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  const double innovation = std::sqrt(1.0 - phi * phi);
  Eigen::MatrixXd draws(length, chains);
  for (int c = 0; c < chains; ++c) {
    double x = gsl_ran_ugaussian(rng.get());
    for (int t = 0; t < length; ++t) {
      x = phi * x + innovation * gsl_ran_ugaussian(rng.get());
      draws(t, c) = x + offset * c;
    }
  }
  return draws;
}

// The ESS of AR(1) draws is N (1 - phi) / (1 + phi). Sokal (1989): the relative sd of an estimated
// integrated autocorrelation time is about √(2 (2M + 1) / N) for a window of M lags; with
// tau = 19, M ≈ 5 tau and N = 160000 that is 5 %, so 20 % is 4 standard errors.
TEST(McmcDiagnostics, EffectiveSampleSizeOfAnAutoregressiveChain) {
  const Eigen::MatrixXd draws = ar1_chains(20000, 8, 0.9, 0.0, 3);
  const double expected = 160000.0 * 0.1 / 1.9;
  EXPECT_NEAR(effective_sample_size(draws) / expected, 1.0, 0.2);
  // Independent draws: ESS = N, here within 4 × √(2 · 3 / N) (M ≈ 1).
  const Eigen::MatrixXd independent = ar1_chains(20000, 8, 0.0, 0.0, 4);
  EXPECT_NEAR(effective_sample_size(independent) / 160000.0, 1.0, 4.0 * std::sqrt(6.0 / 160000.0));
}

TEST(McmcDiagnostics, SplitRHatSeesChainsThatDisagree) {
  EXPECT_LT(split_r_hat(ar1_chains(5000, 4, 0.5, 0.0, 5)), 1.01);
  // Chains half a (marginal) sd apart.
  EXPECT_GT(split_r_hat(ar1_chains(5000, 4, 0.5, 0.5, 5)), 1.1);
  // One chain drifting: its halves disagree although there is a single chain.
  Eigen::MatrixXd drifting = ar1_chains(4000, 1, 0.5, 0.0, 6);
  drifting.col(0) += Eigen::VectorXd::LinSpaced(4000, 0.0, 3.0);
  EXPECT_GT(split_r_hat(drifting), 1.1);
  EXPECT_TRUE(std::isnan(split_r_hat(Eigen::MatrixXd::Ones(100, 2))));
  EXPECT_TRUE(std::isnan(effective_sample_size(Eigen::MatrixXd::Ones(100, 2))));
  EXPECT_TRUE(std::isnan(effective_sample_size(Eigen::MatrixXd::Zero(3, 2))));
}

}  // namespace
