// Tests of surrogate.json (optimizer/surrogate_json.hpp): a saved model predicts exactly as the
// original, and malformed records are refused with a clear message.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "optimizer/model_selection.hpp"
#include "optimizer/surrogate_json.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

TrainingData branin_data() {
  return t::lhs_data(t::branin, t::branin_space(), 18, 6);
}

void expect_same_predictions(const Surrogate& original) {
  const nlohmann::json record = original.to_json();
  const std::unique_ptr<Surrogate> loaded =
      surrogate_from_json(nlohmann::json::parse(record.dump()));
  EXPECT_EQ(loaded->name(), original.name());
  const Eigen::MatrixXd x = t::grid(original.data().space(), 9);
  const Prediction a = original.predict(x);
  const Prediction b = loaded->predict(x);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.sd, b.sd);
  EXPECT_EQ(a.noise_variance, b.noise_variance);
  EXPECT_EQ(loaded->leave_one_out().prediction, original.leave_one_out().prediction);
}

TEST(SurrogateJson, RoundTripReproducesPolynomialPredictions) {
  for (const PolynomialDegree degree :
       {PolynomialDegree::linear, PolynomialDegree::interactions, PolynomialDegree::quadratic}) {
    SCOPED_TRACE(to_string(degree));
    expect_same_predictions(PolynomialSurface(branin_data(), degree));
  }
}

TEST(SurrogateJson, RoundTripReproducesKrigingPredictions) {
  KrigingOptions options;
  options.form = {KernelKind::squared_exponential, PolynomialDegree::linear};
  options.estimate_nugget = true;
  expect_same_predictions(*fit_kriging(branin_data(), options));
  expect_same_predictions(*fit_kriging(branin_data()));
}

TEST(SurrogateJson, RecordLayout) {
  const FactorSpace space(
      {{"laser.power", {200.0, 400.0, false}}, {"laser.hatch", {5e-5, 2.5e-4, true}}});
  const Eigen::MatrixXd x = space.cube().from_cube(t::grid(t::branin_space(), 4));
  const Eigen::VectorXd y = (x.col(0).array() * x.col(1).array()).matrix();
  const nlohmann::json record =
      PolynomialSurface(TrainingData(space, x, y), PolynomialDegree::interactions).to_json();
  EXPECT_EQ(record.at("format"), "dmls-surrogate");
  EXPECT_EQ(record.at("version"), 1);
  EXPECT_EQ(record.at("model"), "interactions");
  EXPECT_EQ(record.at("factors").at(1).at("name"), "laser.hatch");
  EXPECT_EQ(record.at("factors").at(1).at("log_scale"), true);
  EXPECT_EQ(record.at("training").at("x").size(), 16u);
  EXPECT_EQ(record.at("coefficients").at(3).at("factors"), "laser.power*laser.hatch");
  EXPECT_TRUE(record.at("loo").contains("rmse"));
  EXPECT_TRUE(record.at("statistics").contains("q2"));

  const nlohmann::json kriging = fit_kriging(branin_data())->to_json();
  EXPECT_EQ(kriging.at("model"), "kriging");
  EXPECT_EQ(kriging.at("kriging").at("kernel"), "matern52");
  EXPECT_EQ(kriging.at("kriging").at("length_scales").size(), 2u);
}

void expect_refused(const nlohmann::json& record, const std::string& part) {
  try {
    surrogate_from_json(record);
    FAIL() << "expected std::invalid_argument for " << record.dump().substr(0, 80);
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
  }
}

TEST(SurrogateJson, MalformedRecordsThrow) {
  const nlohmann::json good = PolynomialSurface(branin_data(), PolynomialDegree::linear).to_json();
  expect_refused(nlohmann::json::array(), "not a surrogate record");
  nlohmann::json other = good;
  other["format"] = "something-else";
  expect_refused(other, "not a surrogate record");
  nlohmann::json unknown = good;
  unknown["model"] = "neural";
  expect_refused(unknown, "unknown model 'neural'");
  nlohmann::json missing = good;
  missing.erase("training");
  expect_refused(missing, "malformed surrogate record");
  nlohmann::json ragged = good;
  ragged["training"]["x"][0] = {1.0};
  expect_refused(ragged, "training point 0 has 1 values");
}

}  // namespace
