// Tests of the signal-to-noise summary (optimizer/noise_summary.hpp): pure noise is not
// distinguishable, a strong effect is, and an interpolator has no noise.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "optimizer/kriging_fit.hpp"
#include "optimizer/noise_summary.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

// 10 points × 8 runs of sd 1: the threshold is 2 × 1 / sqrt(8) = 0.71.
TEST(NoiseSummary, PureNoiseIsNotDistinguishable) {
  const FactorSpace space = t::forrester_space();
  const auto flat = [](const Eigen::VectorXd&) { return 0.0; };
  const std::unique_ptr<Kriging> model =
      fit_kriging(t::replicated_data(flat, space, t::lhs_points(space, 10, 3), 8, 1.0, 4));
  const NoiseSummary summary = noise_summary(*model);
  EXPECT_NEAR(summary.noise_sd, 1.0, 0.2);
  EXPECT_LT(summary.signal_sd, distinguishable_multiple * summary.noise_sd / std::sqrt(8.0));
  EXPECT_FALSE(summary.distinguishable);
  EXPECT_DOUBLE_EQ(summary.ratio, summary.signal_sd / summary.noise_sd);
  RecordProperty("pure_noise_signal_sd", std::to_string(summary.signal_sd));
}

// 10 x over [0, 1] has sd 10 / sqrt(12) = 2.89 across the space, far above 0.71.
TEST(NoiseSummary, StrongSignalIsDistinguishable) {
  const FactorSpace space = t::forrester_space();
  const auto steep = [](const Eigen::VectorXd& p) { return 10.0 * p(0); };
  const std::unique_ptr<Kriging> model =
      fit_kriging(t::replicated_data(steep, space, t::lhs_points(space, 10, 3), 8, 1.0, 4));
  const NoiseSummary summary = noise_summary(*model);
  EXPECT_NEAR(summary.signal_sd, 10.0 / std::sqrt(12.0), 0.3);
  EXPECT_TRUE(summary.distinguishable);
}

TEST(NoiseSummary, InterpolatorHasNoNoise) {
  const std::unique_ptr<Kriging> model =
      fit_kriging(t::lhs_data(t::forrester, t::forrester_space(), 10, 2));
  const NoiseSummary summary = noise_summary(*model);
  EXPECT_EQ(summary.noise_sd, 0.0);
  EXPECT_EQ(summary.ratio, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(summary.distinguishable);
  EXPECT_THROW(noise_summary(*model, 1), std::invalid_argument);
}

}  // namespace
