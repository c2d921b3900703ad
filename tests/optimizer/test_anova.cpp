// Tests of one-way ANOVA (optimizer/anova.hpp) against hand-computed examples. For an F(2, nu)
// variable P(F' >= f) = (1 + 2 f / nu)^(-nu / 2) exactly, which checks GSL's p-value by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "optimizer/anova.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

// Means 5, 7, 9 of 4 runs each, sample variances 1: grand mean 7, between 4 (4 + 0 + 4) = 32 on
// 2 dof, within 3 × 3 = 9 on 9 dof, F = 16 / 1 = 16.
TEST(Anova, EqualCountsByHand) {
  const AnovaTest test = one_way_anova(Eigen::Vector3d(5.0, 7.0, 9.0), Eigen::Vector3d::Ones(),
                                       Eigen::Vector3d::Constant(4.0));
  EXPECT_DOUBLE_EQ(test.f, 16.0);
  EXPECT_EQ(test.between_dof, 2.0);
  EXPECT_EQ(test.within_dof, 9.0);
  EXPECT_NEAR(test.p_value, std::pow(1.0 + 2.0 * 16.0 / 9.0, -4.5), 1e-12);
}

// Means 1, 2, 4 of 2, 3, 5 runs with variances 0.5, 1, 2: grand mean 2.8, between 2 × 3.24 +
// 3 × 0.64 + 5 × 1.44 = 15.6 on 2 dof, within 0.5 + 2 + 8 = 10.5 on 7 dof, F = 7.8 / 1.5 = 5.2.
TEST(Anova, UnequalCountsByHand) {
  const AnovaTest test = one_way_anova(Eigen::Vector3d(1.0, 2.0, 4.0),
                                       Eigen::Vector3d(0.5, 1.0, 2.0), Eigen::Vector3d(2, 3, 5));
  EXPECT_NEAR(test.f, 5.2, 1e-12);
  EXPECT_EQ(test.within_dof, 7.0);
  EXPECT_NEAR(test.p_value, std::pow(1.0 + 2.0 * 5.2 / 7.0, -3.5), 1e-12);
}

// Replicated data: pure noise is not significant, a strong trend is; the data overload uses the
// means, n_i × noise_variance and the counts.
TEST(Anova, OnReplicatedData) {
  const FactorSpace space = t::forrester_space();
  const Eigen::MatrixXd x = t::lhs_points(space, 10, 3);
  const auto flat = [](const Eigen::VectorXd&) { return 0.0; };
  const auto steep = [](const Eigen::VectorXd& p) { return 10.0 * p(0); };
  const AnovaTest noise = one_way_anova(t::replicated_data(flat, space, x, 8, 1.0, 4));
  const AnovaTest signal = one_way_anova(t::replicated_data(steep, space, x, 8, 1.0, 4));
  EXPECT_EQ(noise.between_dof, 9.0);
  EXPECT_EQ(noise.within_dof, 70.0);
  EXPECT_GT(noise.p_value, 0.05);
  EXPECT_LT(signal.p_value, 1e-6);
  RecordProperty("noise_p", std::to_string(noise.p_value));
  RecordProperty("signal_p", std::to_string(signal.p_value));
}

TEST(Anova, DeterministicRunsGiveAnInfiniteF) {
  const AnovaTest test =
      one_way_anova(Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d::Zero(), Eigen::Vector2d(2, 2));
  EXPECT_EQ(test.f, std::numeric_limits<double>::infinity());
  EXPECT_EQ(test.p_value, 0.0);
}

TEST(Anova, BadInputThrows) {
  const Eigen::Vector2d two(1.0, 2.0);
  EXPECT_THROW(one_way_anova(two, Eigen::Vector3d::Ones(), Eigen::Vector2d(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(one_way_anova(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1),
                             Eigen::VectorXd::Constant(1, 3.0)),
               std::invalid_argument);
  EXPECT_THROW(one_way_anova(two, Eigen::Vector2d::Ones(), Eigen::Vector2d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(one_way_anova(two, Eigen::Vector2d(1.0, -1.0), Eigen::Vector2d(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(
      one_way_anova(Eigen::Vector2d::Ones(), Eigen::Vector2d::Zero(), Eigen::Vector2d(2, 2)),
      std::invalid_argument);
  EXPECT_THROW(one_way_anova(t::lhs_data(t::forrester, t::forrester_space(), 5, 1)),
               std::invalid_argument);
}

}  // namespace
