// Tests of the priors of a calibration (optimizer/prior.hpp): the log densities against GSL's
// closed forms, the truncation to the bounds and the refusals.

#include <gsl/gsl_randist.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "optimizer/prior.hpp"

namespace {

using namespace dmls::optimizer;

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

TEST(Prior, UniformIsTheReciprocalWidth) {
  const Prior prior{PriorKind::uniform, 2.0, 6.0, 0.0, 1.0};
  for (const double x : {2.0, 3.5, 6.0}) EXPECT_DOUBLE_EQ(log_prior(prior, x), std::log(0.25));
}

TEST(Prior, NormalMatchesTheGaussianDensity) {
  const Prior prior{PriorKind::normal, -10.0, 10.0, 1.5, 0.7};
  for (const double x : {-2.0, 0.0, 1.5, 3.1}) {
    EXPECT_NEAR(log_prior(prior, x), std::log(gsl_ran_gaussian_pdf(x - 1.5, 0.7)), 1e-12) << x;
  }
}

// The lognormal density is that of x (with its 1/x), not that of ln x: GSL's lognormal pdf.
TEST(Prior, LognormalIsTheDensityInX) {
  const Prior prior{PriorKind::lognormal, 0.0, 100.0, std::log(2.0), 0.4};
  for (const double x : {0.3, 1.0, 2.0, 7.5}) {
    EXPECT_NEAR(log_prior(prior, x), std::log(gsl_ran_lognormal_pdf(x, std::log(2.0), 0.4)), 1e-12)
        << x;
  }
  EXPECT_EQ(log_prior(prior, 0.0), kMinusInfinity);  // the density vanishes at 0
}

TEST(Prior, MinusInfinityOutsideTheBoundsForEveryKind) {
  for (const PriorKind kind : {PriorKind::uniform, PriorKind::normal, PriorKind::lognormal}) {
    const Prior prior{kind, 0.5, 1.5, 0.0, 1.0};
    EXPECT_EQ(log_prior(prior, 0.4999), kMinusInfinity) << to_string(kind);
    EXPECT_EQ(log_prior(prior, 1.5001), kMinusInfinity) << to_string(kind);
    EXPECT_EQ(log_prior(prior, std::nan("")), kMinusInfinity) << to_string(kind);
    EXPECT_TRUE(std::isfinite(log_prior(prior, 1.0))) << to_string(kind);
  }
}

TEST(Prior, JointPriorIsTheSumOrMinusInfinity) {
  const std::vector<Prior> priors{{PriorKind::uniform, 0.0, 2.0, 0.0, 1.0},
                                  {PriorKind::normal, -5.0, 5.0, 0.0, 1.0}};
  EXPECT_NEAR(log_prior(priors, Eigen::Vector2d(1.0, 0.5)),
              std::log(0.5) + std::log(gsl_ran_ugaussian_pdf(0.5)), 1e-12);
  EXPECT_EQ(log_prior(priors, Eigen::Vector2d(3.0, 0.5)), kMinusInfinity);
  EXPECT_THROW(log_prior(priors, Eigen::Vector3d(1.0, 0.5, 0.0)), std::invalid_argument);
}

TEST(Prior, RefusesPriorsThatAreNoDensity) {
  const auto refused = [](const Prior& prior) {
    EXPECT_THROW(check_prior(prior), std::invalid_argument);
    EXPECT_THROW(log_prior(prior, 0.5), std::invalid_argument);
  };
  refused({PriorKind::uniform, 1.0, 1.0, 0.0, 1.0});
  refused({PriorKind::uniform, 2.0, 1.0, 0.0, 1.0});
  refused({PriorKind::uniform, 0.0, std::numeric_limits<double>::infinity(), 0.0, 1.0});
  refused({PriorKind::normal, 0.0, 1.0, 0.5, 0.0});
  refused({PriorKind::normal, 0.0, 1.0, 0.5, -1.0});
  refused({PriorKind::normal, 0.0, 1.0, std::nan(""), 1.0});
  refused({PriorKind::lognormal, -1.0, 1.0, 0.0, 1.0});
  EXPECT_NO_THROW(check_prior({PriorKind::uniform, 0.0, 1.0, 0.0, -1.0}));  // sd unused
  EXPECT_NO_THROW(check_prior({PriorKind::lognormal, 0.0, 1.0, 0.0, 1.0}));
}

TEST(Prior, KindsByName) {
  for (const PriorKind kind : {PriorKind::uniform, PriorKind::normal, PriorKind::lognormal}) {
    EXPECT_EQ(prior_kind_from_name(to_string(kind)), kind);
  }
  EXPECT_THROW(prior_kind_from_name("gamma"), std::invalid_argument);
}

}  // namespace
