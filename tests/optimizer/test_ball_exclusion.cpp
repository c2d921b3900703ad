// Tests of the neighbourhoods excluded around failed points (optimizer/ball_exclusion.hpp):
// distances on the unit cube of all factors, log scales and bad input.

#include <gtest/gtest.h>

#include <initializer_list>
#include <limits>
#include <stdexcept>

#include "optimizer/ball_exclusion.hpp"

namespace {

using namespace dmls::optimizer;

Eigen::VectorXd point(double a, double b) {
  return Eigen::Vector2d(a, b);
}

/// A point to test and whether the exclusion must contain it.
struct Probe {
  double a = 0.0;
  double b = 0.0;
  bool excluded = false;
};

void expect_probes(const BallExclusion& exclusion, std::initializer_list<Probe> probes) {
  for (const Probe& p : probes) {
    EXPECT_EQ(exclusion.excludes(point(p.a, p.b)), p.excluded) << "(" << p.a << ", " << p.b << ")";
  }
}

TEST(BallExclusion, ExcludesABallOnTheUnitCube) {
  // Factor a spans 10 units, b 1000: a radius of 0.1 is 1 unit of a and 100 of b. At (5.8, 580)
  // each coordinate is inside, but the point is 0.113 > 0.1 from the centre on the cube.
  const FactorSpace space({{"a", {0.0, 10.0, false}}, {"b", {0.0, 1000.0, false}}});
  expect_probes(BallExclusion(space, point(5.0, 500.0).transpose(), 0.1), {{5.0, 500.0, true},
                                                                           {5.99, 500.0, true},
                                                                           {5.0, 401.0, true},
                                                                           {6.01, 500.0, false},
                                                                           {5.0, 399.0, false},
                                                                           {5.8, 580.0, false}});
}

TEST(BallExclusion, MeasuresLogScaledFactorsByRatio) {
  // On a log scale from 1 to 100 a radius of 0.1 is a factor 100^0.1 = 1.585 either way.
  const FactorSpace space({{"a", {1.0, 100.0, true}}, {"b", {0.0, 1.0, false}}});
  expect_probes(BallExclusion(space, point(10.0, 0.5).transpose(), 0.1),
                {{15.8, 0.5, true}, {6.32, 0.5, true}, {15.9, 0.5, false}, {6.30, 0.5, false}});
}

TEST(BallExclusion, EveryFailedPointExcludesItsOwnBall) {
  const FactorSpace space({{"a", {0.0, 1.0, false}}, {"b", {0.0, 1.0, false}}});
  Eigen::MatrixXd failed(2, 2);
  failed << 0.1, 0.1, 0.9, 0.9;
  expect_probes(BallExclusion(space, failed, 0.05),
                {{0.12, 0.1, true}, {0.9, 0.87, true}, {0.5, 0.5, false}});
}

TEST(BallExclusion, NoFailedPointsExcludeNothing) {
  const FactorSpace space({{"a", {0.0, 1.0, false}}, {"b", {0.0, 1.0, false}}});
  expect_probes(BallExclusion(space, Eigen::MatrixXd(0, 2), 0.1), {{0.5, 0.5, false}});
}

TEST(BallExclusion, BadInputThrows) {
  const FactorSpace space({{"a", {0.0, 1.0, false}}, {"b", {0.0, 1.0, false}}});
  EXPECT_THROW(BallExclusion(space, Eigen::MatrixXd::Zero(1, 3), 0.1), std::invalid_argument);
  EXPECT_THROW(
      BallExclusion(space,
                    Eigen::MatrixXd::Constant(1, 2, std::numeric_limits<double>::quiet_NaN()), 0.1),
      std::invalid_argument);
  EXPECT_THROW(BallExclusion(space, Eigen::MatrixXd::Zero(1, 2), -0.1), std::invalid_argument);
  EXPECT_THROW(
      BallExclusion(space, Eigen::MatrixXd::Zero(1, 2), std::numeric_limits<double>::infinity()),
      std::invalid_argument);
}

}  // namespace
