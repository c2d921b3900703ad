// Do the calibration's intervals mean what they say? Over many data sets of known Gaussian noise,
// a 95 % interval must cover the true parameters in about 95 % of them: the least-squares
// interval theta ± 1.96 sd (optimizer/least_squares.hpp) and the posterior's 2.5-97.5 % interval
// under a flat prior (optimizer/mcmc.hpp). The 99.9 % binomial band of 200 data sets is 179-198
// covered: least-squares sds a fifth too small cover one parameter 172 times and fail. Intervals
// too wide show less, since coverage cannot pass 100 %; the sampler's own accuracy is tested on a
// known Gaussian in test_mcmc.cpp.

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "optimizer/least_squares.hpp"
#include "optimizer/mcmc.hpp"

namespace {

using namespace dmls::optimizer;

/// The counts of successes out of `trials` outside which a Binomial(trials, p) count falls with
/// probability at most 0.0005 on each side: a 99.9 % acceptance band.
struct Band {
  int low = 0;
  int high = 0;
};

Band binomial_band(int trials, double p) {
  Band band{0, trials};
  const auto n = static_cast<unsigned>(trials);
  // P(X <= low - 1) <= 0.0005 and P(X >= high + 1) <= 0.0005.
  while (band.low < trials && gsl_cdf_binomial_P(static_cast<unsigned>(band.low), p, n) <= 0.0005) {
    ++band.low;
  }
  while (band.high > 0 &&
         gsl_cdf_binomial_Q(static_cast<unsigned>(band.high - 1), p, n) <= 0.0005) {
    --band.high;
  }
  return band;
}

/// Gaussian noise of sd `sigma`, 10 draws, from GSL's Mersenne twister seeded with `seed`.
Eigen::VectorXd noise(double sigma, unsigned long seed) {
  const std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                         gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  Eigen::VectorXd e(10);
  for (Eigen::Index i = 0; i < 10; ++i) e(i) = gsl_ran_gaussian(rng.get(), sigma);
  return e;
}

constexpr double kZ975 = 1.959963984540054;

// y = A exp(-k t) at 10 times, noise sd 0.05 known: 200 data sets. The model is non-linear, but at
// this noise the linearised interval is close to exact.
TEST(CalibrationCoverage, LeastSquaresIntervalsCoverAtTheirLevel) {
  const double amplitude = 2.0;
  const double rate = 0.8;
  const double sigma = 0.05;
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(10, 0.0, 4.5);
  LeastSquaresOptions options;
  options.starts = 3;
  const int trials = 200;
  int covered[2] = {0, 0};
  for (int seed = 1; seed <= trials; ++seed) {
    const Eigen::ArrayXd y =
        amplitude * (-rate * t).exp() + noise(sigma, static_cast<unsigned long>(seed)).array();
    const auto residuals = [&](const Eigen::VectorXd& theta) {
      return ((theta(0) * (-theta(1) * t).exp() - y) / sigma).matrix().eval();
    };
    const LeastSquaresFit fit = weighted_least_squares(residuals, Eigen::Vector2d(0.5, 0.1),
                                                       Eigen::Vector2d(5.0, 3.0), options);
    const double truth[2] = {amplitude, rate};
    for (Eigen::Index j = 0; j < 2; ++j) {
      if (std::abs(fit.theta(j) - truth[j]) <= kZ975 * fit.sd(j)) ++covered[j];
    }
  }
  const Band band = binomial_band(trials, 0.95);
  for (const int c : covered) {
    EXPECT_GE(c, band.low);
    EXPECT_LE(c, band.high);
  }
}

// y = a + b x at 10 points, noise sd 0.3 known, flat prior on a box far wider than the posterior:
// the posterior is exactly Gaussian, and its 95 % interval covers with probability 0.95. Small
// runs (2 chains of 2000 draws) suffice for a 2-D Gaussian, so 200 data sets take a fraction of a
// second.
TEST(CalibrationCoverage, PosteriorIntervalsCoverAtTheirLevel) {
  const Eigen::Vector2d truth(1.0, 0.5);
  const double sigma = 0.3;
  const Eigen::ArrayXd x = Eigen::ArrayXd::LinSpaced(10, 0.0, 1.0);
  McmcOptions options;
  options.chains = 2;
  options.burn_in = 1000;
  options.samples = 2000;
  options.lower = Eigen::Vector2d(-5.0, -5.0);
  options.upper = Eigen::Vector2d(5.0, 5.0);
  const std::vector<Eigen::VectorXd> starts{Eigen::Vector2d(-1.0, 2.0), Eigen::Vector2d(2.0, -1.0)};
  const int trials = 200;
  int covered[2] = {0, 0};
  for (int seed = 1; seed <= trials; ++seed) {
    const Eigen::ArrayXd y =
        truth(0) + truth(1) * x + noise(sigma, 1000 + static_cast<unsigned long>(seed)).array();
    const LogDensity log_posterior = [&](const Eigen::VectorXd& theta) {
      return -0.5 * ((theta(0) + theta(1) * x - y) / sigma).square().sum();
    };
    options.seed = static_cast<unsigned long>(seed);
    const McmcResult r = sample_posterior(log_posterior, starts, options);
    const Eigen::VectorXd low = r.quantile(0.025);
    const Eigen::VectorXd high = r.quantile(0.975);
    for (Eigen::Index j = 0; j < 2; ++j) {
      if (low(j) <= truth(j) && truth(j) <= high(j)) ++covered[j];
    }
  }
  const Band band = binomial_band(trials, 0.95);
  for (const int c : covered) {
    EXPECT_GE(c, band.low);
    EXPECT_LE(c, band.high);
  }
}

}  // namespace
