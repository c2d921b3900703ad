#include "optimizer/optimisation_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dmls::optimizer {

PointFunction mean_of(std::shared_ptr<const Surrogate> surrogate) {
  if (!surrogate) throw std::invalid_argument("mean_of needs a surrogate");
  return [surrogate = std::move(surrogate)](const Eigen::VectorXd& x) {
    return surrogate->mean(x.transpose())(0);
  };
}

namespace {

double scale_of(double limit) {
  return limit != 0.0 ? std::abs(limit) : 1.0;
}

}  // namespace

double limit_scale(const Constraint& constraint) {
  return scale_of(constraint.limit);
}

bool meets(double value, Relation relation, double limit, double tolerance) {
  const double slack = tolerance * scale_of(limit);
  const double excess = relation == Relation::at_most ? value - limit : limit - value;
  return excess <= slack;
}

double constraint_margin(const std::vector<Constraint>& constraints, const Eigen::VectorXd& point) {
  double margin = std::numeric_limits<double>::infinity();
  for (const Constraint& c : constraints) {
    const double value = c.value(point);
    const double slack = c.relation == Relation::at_most ? c.limit - value : value - c.limit;
    margin = std::min(margin, slack / limit_scale(c));
  }
  return margin;
}

std::string to_string(Relation relation) {
  return relation == Relation::at_most ? "at_most" : "at_least";
}

}  // namespace dmls::optimizer
