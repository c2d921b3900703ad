// Tests of the bootstrap interval of an optimum's location (optimizer/optimum_interval.hpp): the
// noise each observation is redrawn with, the interval's coverage of a known optimum and its
// width against the noise, reproducibility, bounds and infeasible resamples.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "optimizer/kriging_fit.hpp"
#include "optimizer/optimum_interval.hpp"
#include "optimizer/polynomial_surface.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

/// 4 (x - 0.3)² on [0, 1]: minimum at 0.3.
double bowl(const Eigen::VectorXd& x) {
  return 4.0 * (x(0) - 0.3) * (x(0) - 0.3);
}
constexpr double bowl_minimum = 0.3;

/// 0.05, 0.15, ..., 0.95: no point on the minimum, so the model must interpolate to it.
Eigen::MatrixXd ten_points() {
  Eigen::MatrixXd x(10, 1);
  for (Eigen::Index i = 0; i < 10; ++i) x(i, 0) = 0.05 + 0.1 * static_cast<double>(i);
  return x;
}

/// The bowl measured with 8 runs of noise sd `sigma` at each of ten_points().
TrainingData replicated_bowl(double sigma, unsigned long seed) {
  return t::replicated_data(bowl, t::forrester_space(), ten_points(), 8, sigma, seed);
}

/// Small budgets: a 1-D bowl needs no more, and the coverage test runs 8000 optimisations.
OptimiserSettings small_budget() {
  OptimiserSettings settings;
  settings.global_evaluations = 400;
  settings.local_evaluations = 400;
  return settings;
}

OptimumInterval bowl_interval(const TrainingData& data, int resamples, unsigned long seed) {
  const std::unique_ptr<Kriging> model = fit_kriging(data);
  return optimum_interval(*model, SearchSpace::whole(data.space()), Sense::minimise, {},
                          small_budget(), resamples, seed);
}

/// The first variable's interval width.
double width(const OptimumInterval& interval) {
  return interval.variables.at(0).high - interval.variables.at(0).low;
}

// Each observation is redrawn with the best noise estimate there is: the data's known noise of
// each point mean; else the model's noise (a nugget, a polynomial's residual variance); else, for
// an interpolator of noise-free data, the squared leave-one-out RMSE.
TEST(OptimumInterval, RedrawsWithTheBestAvailableNoise) {
  const TrainingData replicated = replicated_bowl(0.15, 1);
  EXPECT_EQ(observation_noise_variance(*fit_kriging(replicated)), replicated.noise_variance());

  const FactorSpace space = t::forrester_space();
  const Eigen::MatrixXd x = t::lhs_points(space, 20, 3);
  const TrainingData single_runs(space, x, t::noisy_runs(bowl, x, 1, 0.2, 5).col(0));
  KrigingOptions nugget;
  nugget.estimate_nugget = true;
  const std::unique_ptr<Kriging> smoother = fit_kriging(single_runs, nugget);
  const double smoother_noise = smoother->predict(x.topRows(1)).noise_variance;
  ASSERT_GT(smoother_noise, 0.0);
  EXPECT_EQ(observation_noise_variance(*smoother),
            Eigen::VectorXd::Constant(x.rows(), smoother_noise));

  const PolynomialSurface quadratic(single_runs, PolynomialDegree::quadratic);
  EXPECT_EQ(observation_noise_variance(quadratic),
            Eigen::VectorXd::Constant(x.rows(), quadratic.predict(x.topRows(1)).noise_variance));

  const std::unique_ptr<Kriging> interpolator = fit_kriging(t::lhs_data(t::forrester, space, 8, 3));
  ASSERT_EQ(interpolator->predict(x.topRows(1)).noise_variance, 0.0);
  const double rmse = interpolator->leave_one_out().rmse;
  ASSERT_GT(rmse, 0.0);
  EXPECT_EQ(observation_noise_variance(*interpolator), Eigen::VectorXd::Constant(8, rmse * rmse));
}

// 40 replicated campaigns of the bowl (8 runs of sd 0.15 at 10 points, seeds 1-40), each with a
// 95 % interval from 200 resamples: the true minimum must lie inside at least 30 of them. The
// interval holds the hyperparameters, whose own uncertainty it cannot see: over 400 campaigns it
// covered 86 %, its width underestimating the fitted optimum's true spread (sd 0.033) by a
// quarter. With coverage 86 % the count is Binomial(40, 0.86) and P(< 30) = 1.9 %; half the
// noise gives 23 of 40. An interval must not be wide for safety either: the median width must
// stay below the true spread's 95 % range, 2 x 1.96 x 0.033 = 0.13, which a refit forgetting the
// known noise (interpolating it, width 0.23) exceeds. (Observed: 35 of 40, median width 0.086.)
TEST(OptimumInterval, CoversTheTrueOptimumOfANoisyQuadratic) {
  int covered = 0;
  std::vector<double> widths;
  for (unsigned long seed = 1; seed <= 40; ++seed) {
    const OptimumInterval interval = bowl_interval(replicated_bowl(0.15, seed), 200, seed);
    ASSERT_EQ(interval.infeasible, 0);
    const VariableInterval& x = interval.variables.at(0);
    if (x.low <= bowl_minimum && bowl_minimum <= x.high) ++covered;
    widths.push_back(width(interval));
  }
  std::sort(widths.begin(), widths.end());
  const double median_width = 0.5 * (widths[19] + widths[20]);
  EXPECT_GE(covered, 30);
  EXPECT_GT(median_width, 0.0);
  EXPECT_LT(median_width, 0.13);
  RecordProperty("covered_of_40", covered);
  RecordProperty("median_width", std::to_string(median_width));
}

// A quarter of the noise sd (the same runs, scaled about their true values) must narrow the
// interval to below 0.6 of its width. Not to a quarter: less noise also earns the model a
// longer length-scale and trust in each point mean, and the width of a kriging optimum falls
// nearer the square root of the noise (seeds 7, 8, 9 gave ratios 0.50, 0.41, 0.41). (Observed:
// 0.0822 against 0.0414.)
TEST(OptimumInterval, ShrinksWithTheNoise) {
  const OptimumInterval noisy = bowl_interval(replicated_bowl(0.15, 7), 200, 3);
  const OptimumInterval quiet = bowl_interval(replicated_bowl(0.15 / 4.0, 7), 200, 3);
  const double noisy_width = width(noisy);
  const double quiet_width = width(quiet);
  EXPECT_GT(quiet_width, 0.0);
  EXPECT_LT(quiet_width, 0.6 * noisy_width);
  RecordProperty("noisy_width", std::to_string(noisy_width));
  RecordProperty("quiet_width", std::to_string(quiet_width));
}

/// A bowl in (a, b) with its minimum at (0.4, 0.6), plus a third factor c that only shifts it.
double shifted_bowl(const Eigen::VectorXd& p) {
  return (p(0) - 0.4) * (p(0) - 0.4) + 2.0 * (p(1) - 0.6) * (p(1) - 0.6) + 0.5 * p(2);
}

// Two of three factors vary (one narrowed), the third is fixed; the data are single noisy runs
// smoothed by a nugget. The intervals are named in the search space's order, ordered
// low <= median <= high, inside the (narrowed) bounds, and identical for the same seed but not
// for another.
TEST(OptimumInterval, ReproducibleOrderedAndWithinTheBounds) {
  const FactorSpace factors(
      {{"a", {0.0, 1.0, false}}, {"b", {0.0, 1.0, false}}, {"c", {0.0, 1.0, false}}});
  const Eigen::MatrixXd x = t::lhs_points(factors, 30, 4);
  const TrainingData data(factors, x, t::noisy_runs(shifted_bowl, x, 1, 0.05, 2).col(0));
  KrigingOptions options;
  options.estimate_nugget = true;
  const std::unique_ptr<Kriging> model = fit_kriging(data, options);
  const SearchSpace space(factors, {"b", "a"}, {{"c", 0.5}}, {{"a", {0.2, 0.9}}});
  const auto interval = [&](unsigned long seed) {
    return optimum_interval(*model, space, Sense::minimise, {}, {}, 100, seed);
  };
  const OptimumInterval first = interval(11);
  const OptimumInterval again = interval(11);
  const OptimumInterval other = interval(12);
  EXPECT_EQ(first.resamples, 100);
  EXPECT_EQ(first.infeasible, 0);
  EXPECT_DOUBLE_EQ(first.level, 0.95);
  ASSERT_EQ(first.variables.size(), 2u);
  EXPECT_EQ(first.variables[0].name, "b");
  EXPECT_EQ(first.variables[1].name, "a");
  for (std::size_t k = 0; k < 2; ++k) {
    const VariableInterval& v = first.variables[k];
    SCOPED_TRACE(v.name);
    const Interval bounds = v.name == "a" ? Interval{0.2, 0.9} : Interval{0.0, 1.0};
    EXPECT_LE(bounds.min, v.low);
    EXPECT_LT(v.low, v.median);
    EXPECT_LT(v.median, v.high);
    EXPECT_LE(v.high, bounds.max);
    EXPECT_EQ(v.low, again.variables[k].low);
    EXPECT_EQ(v.median, again.variables[k].median);
    EXPECT_EQ(v.high, again.variables[k].high);
    EXPECT_NE(v.low, other.variables[k].low);
  }
}

/// Falls all the way to x = 1: the minimum on [0, 1] is on the upper bound.
double slope(const Eigen::VectorXd& x) {
  return 4.0 * (x(0) - 1.3) * (x(0) - 1.3);
}

// An optimum on a bound stays there in most resamples, so the interval reaches the bound: the
// report can say "on the bound, widen the design" with the interval to show it.
TEST(OptimumInterval, AnOptimumOnABoundGivesAnIntervalTouchingIt) {
  const TrainingData data =
      t::replicated_data(slope, t::forrester_space(), ten_points(), 8, 0.15, 5);
  const OptimumInterval interval =
      optimum_interval(*fit_kriging(data), SearchSpace::whole(data.space()), Sense::minimise, {},
                       small_budget(), 200, 1);
  const VariableInterval& x = interval.variables.at(0);
  EXPECT_DOUBLE_EQ(x.high, 1.0);
  EXPECT_LE(x.low, x.median);
  EXPECT_GT(x.low, 0.5);
}

double identity(const Eigen::VectorXd& p) {
  return p(0);
}

// A constraint no point satisfies leaves every resample infeasible: counted, and the interval
// unknown (NaN) rather than made up.
TEST(OptimumInterval, InfeasibleResamplesAreCountedAndLeftOut) {
  const std::unique_ptr<Kriging> model = fit_kriging(replicated_bowl(0.15, 1));
  const OptimumInterval interval =
      optimum_interval(*model, SearchSpace::whole(model->data().space()), Sense::minimise,
                       {{"x", identity, Relation::at_least, 2.0}}, small_budget(), 10, 1);
  EXPECT_EQ(interval.resamples, 10);
  EXPECT_EQ(interval.infeasible, 10);
  EXPECT_TRUE(std::isnan(interval.variables.at(0).low));
  EXPECT_TRUE(std::isnan(interval.variables.at(0).median));
  EXPECT_TRUE(std::isnan(interval.variables.at(0).high));
}

TEST(OptimumInterval, RejectsTooFewResamplesAndLevelsOutsideTheUnitInterval) {
  const std::unique_ptr<Kriging> model = fit_kriging(replicated_bowl(0.15, 1));
  const SearchSpace space = SearchSpace::whole(model->data().space());
  EXPECT_THROW(optimum_interval(*model, space, Sense::minimise, {}, {}, 1), std::invalid_argument);
  for (const double level : {0.0, 1.0, std::nan("")}) {
    EXPECT_THROW(optimum_interval(*model, space, Sense::minimise, {}, {}, 10, 1, level),
                 std::invalid_argument)
        << level;
  }
}

}  // namespace
