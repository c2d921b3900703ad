// Tests of the epsilon-constraint Pareto front (optimizer/pareto_front.hpp) on problems whose
// fronts are known in closed form, one of them non-convex (where a weighted sum finds only the
// two ends).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "optimizer/pareto_front.hpp"

namespace {

using namespace dmls::optimizer;

SearchSpace unit_square() {
  return SearchSpace::whole(FactorSpace({{"x", {0.0, 1.0, false}}, {"y", {0.0, 1.0, false}}}));
}

// min x^2 + y^2 against max x: at the level x >= e the best is (e, 0), objective e^2. The front
// runs from (0, 0) (the objective's own optimum) to (1, 0) (the trade-off's best).
TEST(ParetoFront, FollowsAConvexFrontFromTheOptimumToTheBestTradeOff) {
  const PointFunction norm2 = [](const Eigen::VectorXd& p) { return p.squaredNorm(); };
  const TradeOff x{"x", [](const Eigen::VectorXd& p) { return p(0); }, Sense::maximise};
  const std::vector<FrontPoint> front =
      pareto_front(unit_square(), norm2, Sense::minimise, x, {}, 6);
  ASSERT_EQ(front.size(), 6u);
  EXPECT_NEAR(front.front().trade_off, 0.0, 1e-5);
  EXPECT_NEAR(front.back().trade_off, 1.0, 1e-5);
  for (std::size_t k = 0; k < front.size(); ++k) {
    const FrontPoint& p = front[k];
    EXPECT_NEAR(p.trade_off, k / 5.0, 1e-4) << k;
    EXPECT_NEAR(p.objective, p.trade_off * p.trade_off, 1e-4) << k;
    EXPECT_NEAR(p.point(1), 0.0, 1e-3) << k;
    if (k > 0) {
      EXPECT_GT(p.objective, front[k - 1].objective) << "the objective pays for it";
    }
  }
}

// min x against max y with y <= x^2: the front is y = x^2, concave as a function to trade, so
// every weighted sum w1 x - w2 y = w1 t - w2 t^2 is best at an end; the levels find the middle.
TEST(ParetoFront, FindsTheMiddleOfANonConvexFront) {
  const PointFunction x = [](const Eigen::VectorXd& p) { return p(0); };
  const TradeOff y{"y", [](const Eigen::VectorXd& p) { return p(1); }, Sense::maximise};
  const Constraint under{"y - x^2", [](const Eigen::VectorXd& p) { return p(1) - p(0) * p(0); },
                         Relation::at_most, 0.0};
  const std::vector<FrontPoint> front =
      pareto_front(unit_square(), x, Sense::minimise, y, {under}, 5);
  ASSERT_EQ(front.size(), 5u);
  int interior = 0;
  for (const FrontPoint& p : front) {
    EXPECT_NEAR(p.trade_off, p.objective * p.objective, 1e-4);
    if (p.objective > 0.05 && p.objective < 0.95) ++interior;
  }
  EXPECT_GE(interior, 3);
}

// An infeasible problem has no front; a single level is not a front.
TEST(ParetoFront, IsEmptyWithoutAFeasiblePointAndNeedsTwoLevels) {
  const PointFunction x = [](const Eigen::VectorXd& p) { return p(0); };
  const TradeOff y{"y", [](const Eigen::VectorXd& p) { return p(1); }, Sense::maximise};
  const Constraint impossible{"x + y", [](const Eigen::VectorXd& p) { return p.sum(); },
                              Relation::at_least, 3.0};
  EXPECT_TRUE(pareto_front(unit_square(), x, Sense::minimise, y, {impossible}, 4).empty());
  EXPECT_THROW(pareto_front(unit_square(), x, Sense::minimise, y, {}, 1), std::invalid_argument);
}

TEST(ParetoFront, DominanceNeedsNoWorseInBothAndBetterInOne) {
  const FrontPoint a{Eigen::VectorXd::Zero(1), 1.0, 5.0};
  const FrontPoint b{Eigen::VectorXd::Zero(1), 2.0, 5.0};
  const FrontPoint c{Eigen::VectorXd::Zero(1), 0.5, 4.0};
  EXPECT_TRUE(dominates(a, b, Sense::minimise, Sense::maximise));
  EXPECT_FALSE(dominates(b, a, Sense::minimise, Sense::maximise));
  EXPECT_FALSE(dominates(a, a, Sense::minimise, Sense::maximise));
  EXPECT_FALSE(dominates(a, c, Sense::minimise, Sense::maximise));
  EXPECT_FALSE(dominates(c, a, Sense::minimise, Sense::maximise));
  EXPECT_TRUE(dominates(b, a, Sense::maximise, Sense::maximise));
}

}  // namespace
