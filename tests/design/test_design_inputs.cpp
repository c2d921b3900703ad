// Every design function rejects a request it cannot make with std::invalid_argument and a message
// that names the function and the argument.

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "design/discrepancy.hpp"
#include "design/distance_criteria.hpp"
#include "design/full_factorial.hpp"
#include "design/latin_hypercube.hpp"
#include "design/maximin_latin_hypercube.hpp"
#include "design/sobol_design.hpp"

namespace dmls::design {
namespace {

template <typename Call>
std::string message_of(Call call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no exception)";
}

TEST(DesignInputs, RandomLatinHypercubeNeedsSamplesAndFactors) {
  EXPECT_EQ(message_of([] { random_latin_hypercube(0, 3, 1); }),
            "random_latin_hypercube: samples must be at least 1, got 0");
  EXPECT_EQ(message_of([] { random_latin_hypercube(5, 0, 1); }),
            "random_latin_hypercube: factors must be at least 1, got 0");
  EXPECT_THROW(random_latin_hypercube(-3, 2, 1), std::invalid_argument);
}

TEST(DesignInputs, MaximinNeedsTwoSamplesAndAtMostItsLimit) {
  EXPECT_EQ(message_of([] { maximin_latin_hypercube(1, 3, 1); }),
            "maximin_latin_hypercube: samples must be at least 2, got 1");
  EXPECT_EQ(message_of([] { maximin_latin_hypercube(0, 3, 1); }),
            "maximin_latin_hypercube: samples must be at least 2, got 0");
  EXPECT_EQ(message_of([] { maximin_latin_hypercube(kMaxMaximinSamples + 1, 2, 1); }),
            "maximin_latin_hypercube: samples must be at most 2000, got 2001");
  EXPECT_EQ(message_of([] { maximin_latin_hypercube(8, 0, 1); }),
            "maximin_latin_hypercube: factors must be at least 1, got 0");
}

TEST(DesignInputs, SobolNeedsSamplesAndAtMostFortyFactors) {
  EXPECT_EQ(message_of([] { sobol_design(0, 2); }),
            "sobol_design: samples must be at least 1, got 0");
  EXPECT_EQ(message_of([] { sobol_design(8, 0); }),
            "sobol_design: factors must be at least 1, got 0");
  EXPECT_EQ(message_of([] { sobol_design(8, 41); }),
            "sobol_design: factors must be at most 40, got 41");
}

TEST(DesignInputs, FactorialNeedsTwoLevelsAndAtMostAMillionPoints) {
  EXPECT_EQ(message_of([] { full_factorial(1, 3); }),
            "full_factorial: levels must be at least 2, got 1");
  EXPECT_EQ(message_of([] { full_factorial(3, 0); }),
            "full_factorial: factors must be at least 1, got 0");
  EXPECT_EQ(message_of([] { full_factorial(2, 20); }),
            "full_factorial: 2 levels of 20 factors exceed the limit of 1000000 points");
  EXPECT_THROW(full_factorial(10, 1000), std::invalid_argument);  // no overflow on the way
}

TEST(DesignInputs, MetricsRejectDesignsTheyCannotMeasure) {
  const Eigen::MatrixXd one_point = Eigen::MatrixXd::Constant(1, 2, 0.5);
  EXPECT_EQ(message_of([&] { min_distance(one_point); }),
            "min_distance: the design needs at least 2 points, got 1");
  EXPECT_THROW(phi_p(one_point), std::invalid_argument);
  EXPECT_THROW(phi_p(Eigen::MatrixXd::Constant(2, 2, 0.5), 0.0), std::invalid_argument);
  EXPECT_EQ(message_of([] { centered_l2_discrepancy(Eigen::MatrixXd(0, 2)); }),
            "centered_l2_discrepancy: the design needs at least 1 point, got 0");
  EXPECT_EQ(message_of([] { centered_l2_discrepancy(Eigen::MatrixXd(3, 0)); }),
            "centered_l2_discrepancy: the design has no factors");
  EXPECT_EQ(message_of([] { centered_l2_discrepancy(Eigen::MatrixXd::Constant(2, 1, 1.5)); }),
            "centered_l2_discrepancy: every coordinate must lie in [0, 1]");
  Eigen::MatrixXd not_a_number = Eigen::MatrixXd::Constant(2, 2, 0.5);
  not_a_number(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { min_distance(not_a_number); }),
            "min_distance: the design has a non-finite coordinate");
}

}  // namespace
}  // namespace dmls::design
