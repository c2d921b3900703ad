// Tests of the acquisition functions (optimizer/expected_improvement.hpp) at hand-picked values
// of the closed forms, and against numerical integration.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "optimizer/expected_improvement.hpp"

namespace {

using namespace dmls::optimizer;

// Phi and phi at the points used: phi(0) = 1/sqrt(2 pi) = 0.3989422804, Phi(0.5) = 0.6914624613,
// phi(0.5) = 0.3520653268, Phi(-2) = 0.0227501319, phi(2) = 0.0539909665.
TEST(ExpectedImprovement, MatchesTheClosedFormAtHandPickedValues) {
  // mean = best: sd phi(0).
  EXPECT_NEAR(expected_improvement(1.0, 1.0, 1.0), 0.3989422804, 1e-10);
  EXPECT_NEAR(expected_improvement(5.0, 3.0, 5.0), 3.0 * 0.3989422804, 1e-9);
  // gain 1, sd 2, z = 0.5: 1 Phi(0.5) + 2 phi(0.5).
  EXPECT_NEAR(expected_improvement(0.0, 2.0, 1.0), 0.6914624613 + 2.0 * 0.3520653268, 1e-9);
  // gain -1, sd 0.5, z = -2: -Phi(-2) + 0.5 phi(2).
  EXPECT_NEAR(expected_improvement(2.0, 0.5, 1.0), -0.0227501319 + 0.5 * 0.0539909665, 1e-10);
}

TEST(ExpectedImprovement, WithoutUncertaintyIsThePlainImprovement) {
  EXPECT_DOUBLE_EQ(expected_improvement(0.25, 0.0, 1.0), 0.75);
  EXPECT_DOUBLE_EQ(expected_improvement(2.0, 0.0, 1.0), 0.0);
}

TEST(ExpectedImprovement, EqualsTheIntegralOfTheImprovement) {
  // E[max(best - Y, 0)] by the midpoint rule over +-10 sd.
  const double mean = 0.7;
  const double sd = 0.3;
  const double best = 0.5;
  const int steps = 200000;
  const double h = 20.0 * sd / steps;
  double integral = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double y = mean - 10.0 * sd + (k + 0.5) * h;
    const double density =
        std::exp(-0.5 * std::pow((y - mean) / sd, 2)) / (sd * std::sqrt(2.0 * std::numbers::pi));
    integral += std::max(best - y, 0.0) * density * h;
  }
  EXPECT_NEAR(expected_improvement(mean, sd, best), integral, 1e-9);
}

// gain 1, sd 2 as above (EI = 1.3955931149), noise sd 1.5: factor 1 - 1.5 / sqrt(4 + 2.25) = 0.4.
TEST(AugmentedExpectedImprovement, MatchesTheClosedForm) {
  const double ei = 0.6914624613 + 2.0 * 0.3520653268;
  EXPECT_NEAR(augmented_expected_improvement(0.0, 2.0, 1.0, 1.5), 0.4 * ei, 1e-9);
  // Without noise it is EI, exactly.
  EXPECT_EQ(augmented_expected_improvement(0.0, 2.0, 1.0, 0.0),
            expected_improvement(0.0, 2.0, 1.0));
}

// At a point whose mean is known ever better (sd -> 0) another noisy run there is worth nothing,
// even where the mean beats the effective best; without noise EI stays the plain gain.
TEST(AugmentedExpectedImprovement, VanishesAtAWellKnownPoint) {
  double previous = augmented_expected_improvement(0.5, 1.0, 1.0, 0.3);
  for (const double sd : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const double aei = augmented_expected_improvement(0.5, sd, 1.0, 0.3);
    EXPECT_LT(aei, previous) << sd;
    EXPECT_LT(aei, 0.5 * sd / 0.3 + 1e-12) << sd;  // (1 - 0.3 / hypot) <= sd / 0.3 and EI ~ 0.5
    previous = aei;
  }
  EXPECT_EQ(augmented_expected_improvement(0.5, 0.0, 1.0, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(expected_improvement(0.5, 1e-4, 1.0), 0.5);
}

TEST(ExpectedImprovement, ProbabilityOfFeasibility) {
  EXPECT_DOUBLE_EQ(probability_of_feasibility(2.0, 1.0, Relation::at_most, 2.0), 0.5);
  EXPECT_NEAR(probability_of_feasibility(0.0, 1.0, Relation::at_most, 1.959963985), 0.975, 1e-9);
  EXPECT_NEAR(probability_of_feasibility(0.0, 1.0, Relation::at_least, 1.959963985), 0.025, 1e-9);
  EXPECT_DOUBLE_EQ(probability_of_feasibility(1.0, 0.0, Relation::at_least, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(probability_of_feasibility(1.0, 0.0, Relation::at_most, 0.5), 0.0);
}

}  // namespace
