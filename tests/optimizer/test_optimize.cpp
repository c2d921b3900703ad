// Tests of NLopt optimisation (optimizer/optimise.hpp, optimizer/search_space.hpp) on problems
// with known optima, with and without constraints, on bounds and on subsets of the factors.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "optimizer/nlopt_support.hpp"
#include "optimizer/optimise.hpp"
#include "optimizer/polynomial_surface.hpp"
#include "test_functions.hpp"

namespace {

using namespace dmls::optimizer;
namespace t = dmls::optimizer::testing;

FactorSpace square() {
  return FactorSpace({{"x", {-2.0, 2.0, false}}, {"y", {-2.0, 2.0, false}}});
}

double norm2(const Eigen::VectorXd& p) {
  return p.squaredNorm();
}
double sum(const Eigen::VectorXd& p) {
  return p.sum();
}

template <class Call>
std::string message_of(Call call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no exception";
}

// min x^2 + y^2 subject to x + y >= 1: the constraint is active at (1/2, 1/2), objective 1/2.
TEST(Optimize, ConstrainedMinimumOfTheNorm) {
  const OptimisationResult r = optimise(SearchSpace::whole(square()), norm2, Sense::minimise,
                                        {{"x + y", sum, Relation::at_least, 1.0}});
  EXPECT_NEAR(r.point(0), 0.5, 1e-5);
  EXPECT_NEAR(r.point(1), 0.5, 1e-5);
  EXPECT_NEAR(r.objective, 0.5, 1e-8);
  EXPECT_TRUE(r.feasible);
  ASSERT_EQ(r.constraints.size(), 1u);
  EXPECT_TRUE(r.constraints[0].active);
  EXPECT_TRUE(r.constraints[0].satisfied);
  EXPECT_EQ(r.global_algorithm, "GN_ISRES");
  EXPECT_EQ(r.local_algorithm, "LN_COBYLA");
  for (const VariableResult& v : r.variables) EXPECT_EQ(v.bound, BoundStatus::interior) << v.name;
}

// max x + y subject to x^2 + y^2 <= 1: (1/sqrt 2, 1/sqrt 2), value sqrt 2.
TEST(Optimize, ConstrainedMaximumOnTheUnitDisc) {
  const OptimisationResult r = optimise(SearchSpace::whole(square()), sum, Sense::maximise,
                                        {{"radius^2", norm2, Relation::at_most, 1.0}});
  EXPECT_NEAR(r.point(0), std::sqrt(0.5), 1e-5);
  EXPECT_NEAR(r.point(1), std::sqrt(0.5), 1e-5);
  EXPECT_NEAR(r.objective, std::sqrt(2.0), 1e-7);
  EXPECT_TRUE(r.constraints[0].active);
}

// A value on its limit meets it within the relative tolerance, on either side of the limit, and
// a miss larger than the tolerance is a miss. The quickstart's optimum lies on its build-rate
// bound of 80 mm^2/s, and its verification simulated v h = 7.99999999409481e-05 m^2/s: that
// meets the bound, as it did for the optimiser.
TEST(Optimize, AValueOnItsLimitMeetsItWithinTheTolerance) {
  const double limit = 80e-6;
  EXPECT_TRUE(meets(7.99999999409481e-05, Relation::at_least, limit, 1e-6));
  EXPECT_TRUE(meets(limit * (1 - 0.9e-6), Relation::at_least, limit, 1e-6));
  EXPECT_FALSE(meets(limit * (1 - 1.1e-6), Relation::at_least, limit, 1e-6));
  EXPECT_TRUE(meets(limit * (1 + 0.9e-6), Relation::at_most, limit, 1e-6));
  EXPECT_FALSE(meets(limit * (1 + 1.1e-6), Relation::at_most, limit, 1e-6));
  EXPECT_TRUE(meets(0.9e-6, Relation::at_most, 0.0, 1e-6)) << "a zero limit: slack of 1e-6";
  EXPECT_FALSE(meets(1.1e-6, Relation::at_most, 0.0, 1e-6));
  EXPECT_FALSE(meets(std::nan(""), Relation::at_most, 1.0, 1e-6)) << "no value meets nothing";
}

// An inactive constraint stays inactive: min x^2 + y^2 with x + y <= 1 is the origin.
TEST(Optimize, InactiveConstraintIsReportedInactive) {
  const OptimisationResult r = optimise(SearchSpace::whole(square()), norm2, Sense::minimise,
                                        {{"x + y", sum, Relation::at_most, 1.0}});
  EXPECT_NEAR(r.point.norm(), 0.0, 1e-4);
  EXPECT_TRUE(r.constraints[0].satisfied);
  EXPECT_FALSE(r.constraints[0].active);
}

TEST(Optimize, BraninGlobalMinimumWithDirectAndMlsl) {
  for (const char* global : {"GN_DIRECT_L", "G_MLSL_LDS"}) {
    OptimiserSettings settings;
    settings.global_algorithm = global;
    const OptimisationResult r =
        optimise(SearchSpace::whole(t::branin_space()), t::branin, Sense::minimise, {}, settings);
    EXPECT_NEAR(r.objective, t::branin_minimum, 1e-6) << global;
    EXPECT_EQ(r.global_algorithm, global);
    EXPECT_EQ(r.local_algorithm, "LN_BOBYQA");
  }
}

TEST(Optimize, OptimumOnABoundIsReported) {
  // f = (x - 3)^2 + y^2 on [-2, 2]^2: x at its upper bound, y interior at 0.
  const PointFunction f = [](const Eigen::VectorXd& p) {
    return (p(0) - 3.0) * (p(0) - 3.0) + p(1) * p(1);
  };
  const OptimisationResult r = optimise(SearchSpace::whole(square()), f, Sense::minimise);
  EXPECT_DOUBLE_EQ(r.point(0), 2.0);
  EXPECT_NEAR(r.point(1), 0.0, 1e-6);
  EXPECT_EQ(r.variables[0].bound, BoundStatus::upper);
  EXPECT_EQ(r.variables[1].bound, BoundStatus::interior);
  const nlohmann::json record = to_json(r);
  EXPECT_EQ(record.at("variables").at(0).at("bound"), "upper");
  EXPECT_EQ(record.at("point").at("x"), 2.0);
}

// Only the hatch varies, power is fixed, and the hatch range is narrowed: the optimum of
// -(h - 0.12)^2 - (P - 300)^2 / 1e4 within [0.05, 0.1] is h = 0.1, on the narrowed bound.
TEST(Optimize, SubsetOfVariablesWithFixedValuesAndNarrowedBounds) {
  const FactorSpace space(
      {{"laser.power", {200.0, 400.0, false}}, {"laser.hatch", {0.02, 0.25, true}}});
  const PointFunction f = [](const Eigen::VectorXd& p) {
    return -(p(1) - 0.12) * (p(1) - 0.12) - (p(0) - 300.0) * (p(0) - 300.0) / 1e4;
  };
  const SearchSpace search(space, {"laser.hatch"}, {{"laser.power", 250.0}},
                           {{"laser.hatch", {0.05, 0.1}}});
  const OptimisationResult r = optimise(search, f, Sense::maximise);
  EXPECT_DOUBLE_EQ(r.point(0), 250.0);
  EXPECT_NEAR(r.point(1), 0.1, 1e-9);
  ASSERT_EQ(r.variables.size(), 1u);
  EXPECT_EQ(r.variables[0].name, "laser.hatch");
  EXPECT_EQ(r.variables[0].bound, BoundStatus::upper);
  // Without narrowing the interior optimum h = 0.12 is found.
  const OptimisationResult wide =
      optimise(SearchSpace(space, {"laser.hatch"}, {{"laser.power", 250.0}}), f, Sense::maximise);
  EXPECT_NEAR(wide.point(1), 0.12, 1e-6);
  EXPECT_EQ(wide.variables[0].bound, BoundStatus::interior);
}

TEST(Optimize, SurrogateMeanOfAnExactQuadratic) {
  // 1 + (a - 0.3)^2 + 2 (b - 0.6)^2 sampled exactly: the quadratic surface's minimum is (0.3, 0.6).
  const FactorSpace space({{"a", {0.0, 1.0, false}}, {"b", {0.0, 1.0, false}}});
  const auto f = [](const Eigen::VectorXd& p) {
    return 1.0 + (p(0) - 0.3) * (p(0) - 0.3) + 2.0 * (p(1) - 0.6) * (p(1) - 0.6);
  };
  const auto surface = std::make_shared<PolynomialSurface>(t::lhs_data(f, space, 10, 3),
                                                           PolynomialDegree::quadratic);
  const OptimisationResult r =
      optimise(SearchSpace::whole(space), mean_of(surface), Sense::minimise);
  EXPECT_NEAR(r.point(0), 0.3, 1e-6);
  EXPECT_NEAR(r.point(1), 0.6, 1e-6);
  EXPECT_NEAR(r.objective, 1.0, 1e-10);
}

TEST(Optimize, UnknownAlgorithmThrows) {
  OptimiserSettings settings;
  settings.global_algorithm = "GN_DIRECTL";
  const std::string message = message_of(
      [&] { optimise(SearchSpace::whole(square()), norm2, Sense::minimise, {}, settings); });
  EXPECT_NE(message.find("unknown NLopt algorithm 'GN_DIRECTL'"), std::string::npos) << message;
  EXPECT_NE(message.find("GN_DIRECT_L"), std::string::npos) << message;
  EXPECT_NE(message_of([] { algorithm_from_name("LD_LBFGS"); }).find("needs gradients"),
            std::string::npos);
  EXPECT_EQ(algorithm_from_name("LN_SBPLX"), nlopt::LN_SBPLX);
}

TEST(Optimize, AlgorithmWithoutConstraintsThrows) {
  OptimiserSettings settings;
  settings.global_algorithm = "GN_DIRECT_L";
  const std::string message = message_of([&] {
    optimise(SearchSpace::whole(square()), norm2, Sense::minimise,
             {{"x + y", sum, Relation::at_least, 1.0}}, settings);
  });
  EXPECT_NE(message.find("GN_DIRECT_L does not handle inequality constraints"), std::string::npos)
      << message;
}

TEST(Optimize, BadSearchSpacesThrow) {
  const FactorSpace space(
      {{"laser.power", {200.0, 400.0, false}}, {"laser.hatch", {0.02, 0.25, false}}});
  EXPECT_NE(message_of([&] {
              SearchSpace(space, {"laser.hach"}, {{"laser.power", 300.0}});
            }).find("'laser.hach' is not a factor; the factors are: laser.power, laser.hatch"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              SearchSpace(space, {"laser.hatch"});
            }).find("'laser.power' is neither a variable nor fixed"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              SearchSpace(space, {"laser.hatch"}, {{"laser.power", 500.0}});
            }).find("outside its design range"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              SearchSpace(space, {"laser.hatch"}, {{"laser.power", 300.0}, {"laser.hatch", 0.1}});
            }).find("both a variable and fixed"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              SearchSpace(space, {"laser.hatch"}, {{"laser.power", 300.0}},
                          {{"laser.hatch", {0.01, 0.1}}});
            }).find("leave its design range"),
            std::string::npos);
}

}  // namespace
