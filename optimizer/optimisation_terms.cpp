#include "optimizer/optimisation_terms.hpp"

#include <stdexcept>

namespace dmls::optimizer {

PointFunction mean_of(std::shared_ptr<const Surrogate> surrogate) {
  if (!surrogate) throw std::invalid_argument("mean_of needs a surrogate");
  return [surrogate = std::move(surrogate)](const Eigen::VectorXd& x) {
    return surrogate->mean(x.transpose())(0);
  };
}

std::string to_string(Relation relation) {
  return relation == Relation::at_most ? "at_most" : "at_least";
}

}  // namespace dmls::optimizer
