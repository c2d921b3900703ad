#pragma once
// The vocabulary of an optimisation problem: functions of a point, the direction of the
// objective, and inequality constraints.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

/// The size a constraint's slack is measured against: |limit|, or 1 for a zero limit. Limits in
/// SI units are often far below 1 (a build rate of 8e-5 m^2/s), where an absolute slack would
/// accept a violation of percents.
double limit_scale(const Constraint& constraint);

/// Whether `value` keeps `relation` to `limit` within `tolerance` times limit_scale: the one
/// judgement of "satisfied" for the optimiser's result and for a simulation of it, so that a
/// value on its limit (an active build-rate bound, v h = 80 mm^2/s in floating point) is not
/// satisfied by the one and missed by the other.
bool meets(double value, Relation relation, double limit, double tolerance);

/// How far `point` lies inside the constraints: the smallest slack (limit - g or g - limit) over
/// limit_scale, negative where a constraint is broken; +infinity without constraints.
double constraint_margin(const std::vector<Constraint>& constraints, const Eigen::VectorXd& point);

/// The predicted mean of a surrogate as a function of one point.
PointFunction mean_of(std::shared_ptr<const Surrogate> surrogate);

/// "at_most", "at_least".
std::string to_string(Relation relation);

}  // namespace dmls::optimizer
