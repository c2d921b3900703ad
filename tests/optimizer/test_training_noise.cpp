// Tests of the known noise of training data (optimizer/training_data.hpp): validation, the pooled
// run variance by hand and on synthetic replicates, subset() and with(), and surrogate.json.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "optimizer/kriging_fit.hpp"
#include "optimizer/surrogate_json.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

TrainingData three_points(Eigen::VectorXd noise, Eigen::VectorXd replicates) {
  const FactorSpace space = t::forrester_space();
  return TrainingData(space, Eigen::Vector3d(0.1, 0.5, 0.9), Eigen::Vector3d(1.0, 2.0, 0.5),
                      std::move(noise), std::move(replicates));
}

TEST(TrainingNoise, WithoutNoiseNothingIsKnown) {
  const TrainingData data = t::lhs_data(t::forrester, t::forrester_space(), 5, 1);
  EXPECT_FALSE(data.has_noise());
  EXPECT_EQ(data.noise_variance().size(), 0);
  EXPECT_EQ(data.replicates(), Eigen::VectorXd::Ones(5));
  EXPECT_TRUE(std::isnan(data.pooled_run_variance()));
  EXPECT_FALSE(data.with(data.x().topRows(1), data.y().head(1)).has_noise());
}

// Runs per point 4, 1, 3 with mean variances 0.5, 7, 2 (run variances 2, 7, 6): the single run
// has no degrees of freedom, so the pool is (3 × 2 + 2 × 6) / (3 + 2) = 3.6.
TEST(TrainingNoise, PooledRunVarianceByHand) {
  const TrainingData data =
      three_points(Eigen::Vector3d(0.5, 7.0, 2.0), Eigen::Vector3d(4.0, 1.0, 3.0));
  EXPECT_TRUE(data.has_noise());
  EXPECT_DOUBLE_EQ(data.pooled_run_variance(), 3.6);
  // Without any replicate the given run variances count alike: (2 + 7 + 6) / 3 = 5.
  EXPECT_DOUBLE_EQ(
      three_points(Eigen::Vector3d(2.0, 7.0, 6.0), Eigen::Vector3d::Ones()).pooled_run_variance(),
      5.0);
}

// 10 points × 8 runs of sd 0.5: the pool has 70 degrees of freedom, so its sd estimate is good to
// about 1/sqrt(140) = 8.5 %; 20 % is a 2.4-sigma bound.
TEST(TrainingNoise, PooledRunVarianceRecoversTheNoise) {
  const FactorSpace space = t::forrester_space();
  const double sigma = 0.5;
  const TrainingData data =
      t::replicated_data(t::forrester, space, t::lhs_points(space, 10, 3), 8, sigma, 11);
  const double estimate = std::sqrt(data.pooled_run_variance());
  EXPECT_NEAR(estimate, sigma, 0.2 * sigma);
  const std::unique_ptr<Kriging> model = fit_kriging(data);
  EXPECT_NEAR(std::sqrt(model->predict(data.x().topRows(1)).noise_variance), sigma, 0.2 * sigma);
  RecordProperty("pooled_run_sd", std::to_string(estimate));
}

TEST(TrainingNoise, SubsetAndWithCarryTheNoise) {
  const TrainingData data =
      three_points(Eigen::Vector3d(0.5, 7.0, 2.0), Eigen::Vector3d(4.0, 1.0, 3.0));
  const TrainingData picked = data.subset({2, 0});
  ASSERT_TRUE(picked.has_noise());
  EXPECT_EQ(picked.noise_variance(), Eigen::Vector2d(2.0, 0.5));
  EXPECT_EQ(picked.replicates(), Eigen::Vector2d(3.0, 4.0));
  // New points are single runs with the pooled run variance.
  const TrainingData grown =
      data.with(Eigen::MatrixXd::Constant(1, 1, 0.3), Eigen::Vector<double, 1>(1.5));
  ASSERT_EQ(grown.size(), 4);
  EXPECT_DOUBLE_EQ(grown.noise_variance()(3), 3.6);
  EXPECT_DOUBLE_EQ(grown.replicates()(3), 1.0);
  EXPECT_EQ(grown.noise_variance().head(3), data.noise_variance());
}

TEST(TrainingNoise, BadNoiseThrows) {
  EXPECT_THROW(three_points(Eigen::Vector2d(0.5, 1.0), Eigen::Vector3d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(three_points(Eigen::Vector3d::Ones(), Eigen::Vector2d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(three_points(Eigen::Vector3d(0.5, -1.0, 1.0), Eigen::Vector3d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(three_points(Eigen::Vector3d(0.5, NAN, 1.0), Eigen::Vector3d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(three_points(Eigen::Vector3d::Ones(), Eigen::Vector3d(1.0, 0.0, 2.0)),
               std::invalid_argument);
}

TEST(TrainingNoise, SurrogateJsonRoundTripsTheNoise) {
  const FactorSpace space = t::branin_space();
  const TrainingData data =
      t::replicated_data(t::branin, space, t::lhs_points(space, 12, 4), 4, 5.0, 7);
  const std::unique_ptr<Kriging> model = fit_kriging(data);
  const nlohmann::json record = nlohmann::json::parse(model->to_json().dump());
  EXPECT_EQ(record.at("kriging").at("noise"), "replicates");
  const TrainingData read = training_data_from_json(record);
  ASSERT_TRUE(read.has_noise());
  EXPECT_EQ(read.noise_variance(), data.noise_variance());
  EXPECT_EQ(read.replicates(), data.replicates());
  const std::unique_ptr<Surrogate> loaded = surrogate_from_json(record);
  const Eigen::MatrixXd x = t::grid(space, 7);
  EXPECT_EQ(loaded->predict(x).mean, model->predict(x).mean);
  EXPECT_EQ(loaded->predict(x).sd, model->predict(x).sd);
  EXPECT_EQ(loaded->predict(x).noise_variance, model->predict(x).noise_variance);
  // A record that claims replicate noise without the data's noise is malformed.
  nlohmann::json stripped = record;
  stripped["training"].erase("noise_variance");
  stripped["training"].erase("replicates");
  EXPECT_FALSE(training_data_from_json(stripped).has_noise());
  EXPECT_THROW(surrogate_from_json(stripped), std::invalid_argument);
}

}  // namespace
