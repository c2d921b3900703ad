// Tests of validation (optimizer/validation.hpp, optimizer/cross_validation.hpp) and of the
// automatic model choice (optimizer/model_selection.hpp).

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "optimizer/cross_validation.hpp"
#include "optimizer/model_selection.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

double quadratic(const Eigen::VectorXd& x) {
  return 1.0 + x(0) - 2.0 * x(1) + 0.7 * x(0) * x(1) + 3.0 * x(1) * x(1);
}

TEST(CrossValidation, SummaryByHand) {
  // Residuals 1, -1, 2 about y = 1, 2, 6 (mean 3, SST = 4 + 1 + 9 = 14).
  const Eigen::Vector3d y(1.0, 2.0, 6.0);
  const Validation v =
      validation_of(y, Eigen::Vector3d(0.0, 3.0, 4.0), Eigen::Vector3d(1.0, 2.0, 4.0));
  EXPECT_DOUBLE_EQ(v.rmse, std::sqrt(6.0 / 3.0));
  EXPECT_DOUBLE_EQ(v.q2, 1.0 - 6.0 / 14.0);
  EXPECT_DOUBLE_EQ(v.standardised(0), 1.0);
  EXPECT_DOUBLE_EQ(v.standardised(1), -0.5);
  EXPECT_DOUBLE_EQ(v.standardised(2), 0.5);
}

// With one fold per point, k-fold cross-validation is leave-one-out by brute force: it must equal
// each model's closed form when the factory keeps the hyperparameters.
TEST(CrossValidation, KFoldWithOneFoldPerPointEqualsClosedFormLoo) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 14, 21);
  const PolynomialSurface quadratic_surface(data, PolynomialDegree::quadratic);
  const Kriging kriging(data, {KernelKind::matern52, PolynomialDegree::linear},
                        {Eigen::Vector2d(0.4, 0.25), 1e-4, 100.0});
  for (const Surrogate* model : {static_cast<const Surrogate*>(&quadratic_surface),
                                 static_cast<const Surrogate*>(&kriging)}) {
    SCOPED_TRACE(model->name());
    const SurrogateFactory same = [model](const TrainingData& d) { return model->refit(d); };
    const Validation brute = k_fold(data, same, static_cast<int>(data.size()));
    const Validation& closed = model->leave_one_out();
    for (Eigen::Index i = 0; i < data.size(); ++i) {
      EXPECT_NEAR(brute.prediction(i), closed.prediction(i), 1e-8) << i;
      EXPECT_NEAR(brute.sd(i), closed.sd(i), 1e-8) << i;
    }
    EXPECT_NEAR(brute.rmse, closed.rmse, 1e-9);
    EXPECT_NEAR(brute.q2, closed.q2, 1e-9);
  }
}

TEST(CrossValidation, KFoldIsSeededAndCoversEveryPoint) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 20, 4);
  const SurrogateFactory fit = factory_for(PolynomialDegree::quadratic);
  const Validation a = k_fold(data, fit, 5, 7);
  const Validation b = k_fold(data, fit, 5, 7);
  EXPECT_EQ(a.prediction, b.prediction);
  EXPECT_TRUE(a.prediction.allFinite());
  EXPECT_TRUE(a.sd.allFinite());
  EXPECT_GT(a.rmse, 0.0);
}

TEST(CrossValidation, BadFoldCountThrows) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 8, 4);
  const SurrogateFactory fit = factory_for(PolynomialDegree::linear);
  EXPECT_THROW(k_fold(data, fit, 1), std::invalid_argument);
  EXPECT_THROW(k_fold(data, fit, 9), std::invalid_argument);
  // Two folds of 4 points cannot fit a quadratic (6 coefficients): the fold is named.
  try {
    k_fold(data, factory_for(PolynomialDegree::quadratic), 2);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("fold 1"), std::string::npos) << error.what();
  }
}

TEST(CrossValidation, AutoPicksTheQuadraticForQuadraticData) {
  const TrainingData data = t::lhs_data(quadratic, t::branin_space(), 16, 8);
  const Selection selection = fit_by_name(data, "auto");
  EXPECT_EQ(selection.model->name(), "quadratic");
  ASSERT_EQ(selection.candidates.size(), 6u);
  for (const CandidateFit& c : selection.candidates) EXPECT_TRUE(c.failure.empty()) << c.name;
}

TEST(CrossValidation, AutoPicksKrigingForBranin) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 20, 8);
  const Selection selection = fit_by_name(data, "auto");
  EXPECT_EQ(selection.model->name().rfind("kriging", 0), 0u) << selection.model->name();
  double best = std::numeric_limits<double>::infinity();
  for (const CandidateFit& c : selection.candidates) best = std::min(best, c.loo_rmse);
  EXPECT_EQ(selection.model->leave_one_out().rmse, best);
}

TEST(CrossValidation, AutoSkipsModelsWithTooFewPoints) {
  // 8 points in 3 factors: linear (4) fits, interactions (7) and quadratic (10) do not.
  const TrainingData data = t::lhs_data(t::ishigami, t::ishigami_space(), 8, 2);
  const Selection selection = fit_by_name(data, "auto");
  ASSERT_EQ(selection.candidates.size(), 6u);
  EXPECT_TRUE(selection.candidates[0].failure.empty());
  EXPECT_NE(selection.candidates[1].failure.find("needs at least 9 points"), std::string::npos);
  EXPECT_NE(selection.candidates[2].failure.find("needs at least 12 points"), std::string::npos);
}

// Forrester plus N(0, 1) single runs at 30 points: the interpolators chase the noise, and
// leave-one-out prefers the nugget candidate, which comes last.
TEST(CrossValidation, AutoSmoothsANoisyResponse) {
  const FactorSpace space = t::forrester_space();
  const Eigen::MatrixXd x = t::lhs_points(space, 30, 6);
  const TrainingData data(space, x, t::noisy_runs(t::forrester, x, 1, 1.0, 8).col(0));
  const Selection selection = fit_by_name(data, "auto");
  ASSERT_EQ(selection.candidates.size(), 6u);
  EXPECT_EQ(selection.candidates.back().name, "kriging (matern52, constant trend, nugget)");
  EXPECT_EQ(selection.model->name(), "kriging (matern52, constant trend, nugget)");
  // When the nugget is asked for already, the Matérn candidate is the smoothing one.
  KrigingOptions nugget;
  nugget.estimate_nugget = true;
  EXPECT_EQ(fit_by_name(data, "auto", nugget).candidates.size(), 5u);
}

// With known noise every kriging candidate is stochastic kriging.
TEST(CrossValidation, AutoUsesKnownNoise) {
  const FactorSpace space = t::branin_space();
  const TrainingData data =
      t::replicated_data(t::branin, space, t::lhs_points(space, 20, 8), 4, 2.0, 9);
  const Selection selection = fit_by_name(data, "auto");
  EXPECT_EQ(selection.candidates[3].name, "kriging (matern52, constant trend, replicate noise)");
  EXPECT_EQ(selection.candidates[5].name,
            "kriging (matern52, constant trend, nugget, replicate noise)");
  for (const CandidateFit& c : selection.candidates) EXPECT_TRUE(c.failure.empty()) << c.name;
}

TEST(CrossValidation, NamedModelsAndUnknownNames) {
  const TrainingData data = t::lhs_data(t::branin, t::branin_space(), 12, 3);
  EXPECT_EQ(fit_by_name(data, "linear").model->name(), "linear");
  EXPECT_EQ(fit_by_name(data, "kriging").model->name(), "kriging (matern52, constant trend)");
  try {
    fit_by_name(data, "cubic");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("unknown model 'cubic'"), std::string::npos) << message;
    EXPECT_NE(message.find("auto, linear, interactions, quadratic, kriging"), std::string::npos)
        << message;
  }
  // Not a surrogate.model choice of the campaign schema: a constant fits no factor effect.
  EXPECT_THROW(fit_by_name(data, "constant"), std::invalid_argument);
}

TEST(CrossValidation, ConstantResponseIsReportedOnce) {
  const FactorSpace space = t::branin_space();
  const TrainingData data(space, t::grid(space, 4), Eigen::VectorXd::Constant(16, 1.0));
  try {
    fit_by_name(data, "auto");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("the response is constant", 0), 0u) << error.what();
  }
}

}  // namespace
