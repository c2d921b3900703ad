#pragma once
// The vocabulary of an optimisation problem: functions of a point, the direction of the
// objective, and inequality constraints.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

/// A function of one full point (every factor, in factor units, in the factor space's order).
using PointFunction = std::function<double(const Eigen::VectorXd&)>;

enum class Sense { minimise, maximise };

/// g(x) <= limit or g(x) >= limit.
enum class Relation { at_most, at_least };

/// An inequality constraint on a function of the point: a response's prediction ("peak
/// temperature at most 2900 K") or a derived quantity ("energy density at least 50 J/mm³").
struct Constraint {
  std::string name{};
  PointFunction value{};
  Relation relation = Relation::at_most;
  double limit = 0.0;
};

/// The predicted mean of a surrogate as a function of one point.
PointFunction mean_of(std::shared_ptr<const Surrogate> surrogate);

/// "at_most", "at_least".
std::string to_string(Relation relation);

}  // namespace dmls::optimizer
