// Tests of efficient global optimisation (optimizer/ego.hpp) on the Branin and Forrester
// functions, whose minima are known.

#include <gtest/gtest.h>

#include <cmath>

#include "optimizer/ego.hpp"
#include "optimizer/expected_improvement.hpp"
#include "optimizer/kriging_fit.hpp"
#include "optimizer/polynomial_surface.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

// 10 LHS points and 8 rounds of 3: 34 evaluations of Branin.
TEST(Ego, FindsTheBraninMinimum) {
  const FactorSpace space = t::branin_space();
  const Eigen::MatrixXd initial = t::lhs_points(space, 10, 1);
  const EgoResult result = minimise_by_ego(t::branin, space, initial, 8, 3);
  EXPECT_NEAR(result.best_value, t::branin_minimum, 1e-2);
  EXPECT_LE(result.data.size(), 34);
}

// 5 LHS points and 7 rounds of 2: 19 evaluations of Forrester.
TEST(Ego, ConstantLiarFindsTheForresterMinimum) {
  const FactorSpace space = t::forrester_space();
  EgoOptions options;
  options.strategy = BatchStrategy::constant_liar;
  const Eigen::MatrixXd initial = t::lhs_points(space, 5, 2);
  const EgoResult result = minimise_by_ego(t::forrester, space, initial, 7, 2, options);
  EXPECT_NEAR(result.best_value, -6.02074, 1e-3);
  EXPECT_NEAR(result.best_point(0), 0.75725, 1e-3);
  EXPECT_LE(result.data.size(), 19);
}

TEST(Ego, BatchPointsAreDistinctAndInside) {
  const FactorSpace space = t::branin_space();
  const TrainingData data = t::lhs_data(t::branin, space, 12, 3);
  const SurrogateFactory fit = [](const TrainingData& d) -> std::unique_ptr<Surrogate> {
    return fit_kriging(d);
  };
  for (const BatchStrategy strategy :
       {BatchStrategy::kriging_believer, BatchStrategy::constant_liar}) {
    const Batch batch =
        propose_batch(data, fit, {SearchSpace::whole(space), Sense::minimise, 4, strategy});
    ASSERT_EQ(batch.points.rows(), 4);
    const Eigen::MatrixXd cube = space.cube().to_cube(batch.points);
    EXPECT_GE(cube.minCoeff(), 0.0);
    EXPECT_LE(cube.maxCoeff(), 1.0);
    for (Eigen::Index i = 0; i < 4; ++i) {
      EXPECT_GT(batch.acquisition(i), 0.0);
      for (Eigen::Index j = 0; j < i; ++j) {
        EXPECT_GT((cube.row(i) - cube.row(j)).norm(), 1e-3) << i << ", " << j;
      }
    }
  }
}

// Minimise x on [0, 1] subject to g(x) = x >= 0.6, g modelled exactly by a linear surface: every
// proposal is feasible, and the first lies on the constraint.
TEST(Ego, FeasibilityKeepsProposalsFeasible) {
  const FactorSpace space({{"x", {0.0, 1.0, false}}});
  const auto identity = [](const Eigen::VectorXd& p) { return p(0); };
  const auto objective = [](const Eigen::VectorXd& p) { return p(0) + 0.1 * std::sin(9.0 * p(0)); };
  const TrainingData data = t::lhs_data(objective, space, 6, 5);
  const auto g = std::make_shared<PolynomialSurface>(
      TrainingData(space, data.x(), t::evaluate(identity, data.x())), PolynomialDegree::linear);
  BatchRequest request{SearchSpace::whole(space), Sense::minimise, 2};
  request.constraints.push_back({"g", g, Relation::at_least, 0.6});
  const Batch batch = propose_batch(
      data, [](const TrainingData& d) -> std::unique_ptr<Surrogate> { return fit_kriging(d); },
      request);
  for (Eigen::Index i = 0; i < batch.points.rows(); ++i) EXPECT_GE(batch.points(i, 0), 0.6 - 1e-9);
}

// Forrester's minimum (x = 0.757) lies in a band where every evaluation fails, as a simulation
// fails in part of a campaign's space. A failed point adds nothing to the data, so unless it is
// remembered the same data propose it again; remembered, it excludes its neighbourhood and the
// search moves on.
TEST(Ego, FailedPointsAreNotProposedAgain) {
  const FactorSpace space = t::forrester_space();
  const auto fails = [](double x) { return x > 0.65 && x < 0.85; };
  const Eigen::MatrixXd initial =
      (Eigen::MatrixXd(6, 1) << 0.0, 0.2, 0.4, 0.6, 0.9, 1.0).finished();
  TrainingData data(space, initial, t::evaluate(t::forrester, initial));
  const SurrogateFactory fit = [](const TrainingData& d) -> std::unique_ptr<Surrogate> {
    return fit_kriging(d);
  };
  BatchRequest request{SearchSpace::whole(space)};
  request.failed = Eigen::MatrixXd(0, 1);
  for (int round = 0; round < 8; ++round) {
    const double x = propose_batch(data, fit, request).points(0, 0);
    for (Eigen::Index i = 0; i < request.failed.rows(); ++i) {
      EXPECT_GE(std::abs(x - request.failed(i, 0)), request.failure_radius) << "round " << round;
    }
    if (!fails(x)) {
      data = data.with(Eigen::MatrixXd::Constant(1, 1, x),
                       Eigen::VectorXd::Constant(1, t::forrester(Eigen::VectorXd::Constant(1, x))));
      continue;
    }
    request.failed.conservativeResize(request.failed.rows() + 1, 1);
    request.failed(request.failed.rows() - 1, 0) = x;
  }
  EXPECT_GE(request.failed.rows(), 1) << "the search never tried the failing band";
  EXPECT_GT(data.size(), initial.rows()) << "the search stayed stuck at the failing band";
}

// Noisy Branin means (4 runs of sd 5) at 12 points, a batch of 5 with a wide separation of 0.2
// (a fifth of each range): every proposal keeps it to every training point and to the others.
TEST(Ego, NoisyBatchPointsKeepTheirSeparation) {
  const FactorSpace space = t::branin_space();
  const TrainingData data =
      t::replicated_data(t::branin, space, t::lhs_points(space, 12, 3), 4, 5.0, 17);
  const SurrogateFactory fit = [](const TrainingData& d) -> std::unique_ptr<Surrogate> {
    return fit_kriging(d);
  };
  ASSERT_GT(fit(data)->predict(data.x().topRows(1)).noise_variance, 0.0);
  for (const BatchStrategy strategy :
       {BatchStrategy::kriging_believer, BatchStrategy::constant_liar}) {
    BatchRequest request{SearchSpace::whole(space), Sense::minimise, 5, strategy};
    request.min_separation = 0.2;
    const Batch batch = propose_batch(data, fit, request);
    const Eigen::MatrixXd cube = space.cube().to_cube(batch.points);
    const Eigen::MatrixXd training = data.cube_x();
    for (Eigen::Index i = 0; i < cube.rows(); ++i) {
      EXPECT_GT(batch.acquisition(i), 0.0) << i;
      for (Eigen::Index j = 0; j < training.rows(); ++j) {
        EXPECT_GE((cube.row(i) - training.row(j)).norm(), 0.2) << i << " to training " << j;
      }
      for (Eigen::Index j = 0; j < i; ++j) {
        EXPECT_GE((cube.row(i) - cube.row(j)).norm(), 0.2) << i << ", " << j;
      }
    }
  }
}

// Without noise too, the points of one batch keep their distance from each other (a constant
// liar pretends the best value at each chosen point, which on its own can leave the acquisition
// highest right beside it).
TEST(Ego, NoiseFreeBatchPointsKeepTheirSeparationFromEachOther) {
  const FactorSpace space = t::branin_space();
  const Eigen::MatrixXd x = t::lhs_points(space, 10, 3);
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) y(i) = t::branin(x.row(i).transpose());
  const TrainingData data(space, x, y);
  const SurrogateFactory fit = [](const TrainingData& d) -> std::unique_ptr<Surrogate> {
    return fit_kriging(d);
  };
  ASSERT_EQ(fit(data)->predict(data.x().topRows(1)).noise_variance, 0.0);
  for (const BatchStrategy strategy :
       {BatchStrategy::kriging_believer, BatchStrategy::constant_liar}) {
    BatchRequest request{SearchSpace::whole(space), Sense::minimise, 6, strategy};
    request.min_separation = 0.25;
    const Batch batch = propose_batch(data, fit, request);
    const Eigen::MatrixXd cube = space.cube().to_cube(batch.points);
    for (Eigen::Index i = 0; i < cube.rows(); ++i) {
      for (Eigen::Index j = 0; j < i; ++j) {
        EXPECT_GE((cube.row(i) - cube.row(j)).norm(), 0.25) << i << ", " << j;
      }
    }
  }
}

// With noise the acquisition is AEI against the effective best: the model's mean at the training
// point minimising mean + sd, not the best (lucky) observed mean.
TEST(Ego, NoisyAcquisitionIsAugmentedExpectedImprovement) {
  const FactorSpace space = t::forrester_space();
  const TrainingData data =
      t::replicated_data(t::forrester, space, t::lhs_points(space, 8, 2), 2, 1.0, 5);
  const std::unique_ptr<Kriging> model = fit_kriging(data);
  const Prediction at_data = model->predict(data.x());
  Eigen::Index effective = 0;
  (at_data.mean + at_data.sd).minCoeff(&effective);
  const double effective_best = at_data.mean(effective);
  ASSERT_GT(std::abs(effective_best - data.y().minCoeff()), 0.05);
  const Batch batch = propose_batch(
      data, [](const TrainingData& d) -> std::unique_ptr<Surrogate> { return fit_kriging(d); },
      {SearchSpace::whole(space)});
  const Prediction p = model->predict(batch.points.topRows(1));
  EXPECT_NEAR(batch.acquisition(0),
              augmented_expected_improvement(p.mean(0), p.sd(0), effective_best,
                                             std::sqrt(p.noise_variance)),
              1e-12);
}

// Maximising -f is minimising f: the same noisy data, negated, give the same first proposal.
TEST(Ego, NoisyMaximisationMirrorsMinimisation) {
  const FactorSpace space = t::forrester_space();
  const TrainingData data =
      t::replicated_data(t::forrester, space, t::lhs_points(space, 8, 2), 4, 0.5, 3);
  const TrainingData negated(space, data.x(), -data.y(), data.noise_variance(), data.replicates());
  const SurrogateFactory fit = [](const TrainingData& d) -> std::unique_ptr<Surrogate> {
    return fit_kriging(d);
  };
  const Batch low = propose_batch(data, fit, {SearchSpace::whole(space), Sense::minimise});
  const Batch high = propose_batch(negated, fit, {SearchSpace::whole(space), Sense::maximise});
  EXPECT_NEAR(low.points(0, 0), high.points(0, 0), 1e-6);
  EXPECT_NEAR(low.acquisition(0), high.acquisition(0), 1e-9);
}

TEST(Ego, BadArgumentsThrow) {
  const FactorSpace space = t::forrester_space();
  EXPECT_THROW(minimise_by_ego(t::forrester, space, Eigen::MatrixXd::Zero(5, 2), 1, 1),
               std::invalid_argument);
  EXPECT_THROW(minimise_by_ego(t::forrester, space, Eigen::MatrixXd::Zero(5, 1), 1, 0),
               std::invalid_argument);
}

}  // namespace
