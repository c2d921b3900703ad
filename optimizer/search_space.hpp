#pragma once
// The part of a factor space an optimiser searches: some factors vary, the rest are held fixed.
//
// "Which hatch is best at this power and speed?" varies one factor of three. The optimisers work
// on the unit cube of the varied factors (log scales kept), so one box fits every algorithm.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "optimizer/factor_space.hpp"

namespace dmls::optimizer {

/// An interval in factor units.
struct Interval {
  double min = 0.0;
  double max = 0.0;
};

/// Variables (a subset of the factors, optionally with narrowed bounds) and fixed values for all
/// other factors.
class SearchSpace {
 public:
  /// Throws std::invalid_argument for a name that is not a factor, a factor both varied and fixed
  /// or neither, a fixed value outside the factor's bounds, or narrowed bounds outside them.
  SearchSpace(FactorSpace factors, std::vector<std::string> variables,
              std::map<std::string, double> fixed = {},
              std::map<std::string, Interval> narrowed = {});

  /// Every factor varies within its bounds.
  static SearchSpace whole(FactorSpace factors);

  const FactorSpace& factors() const { return factors_; }
  /// Number of variables.
  Eigen::Index dimension() const { return variable_space_.dimension(); }
  /// The variables, with their (narrowed) bounds.
  const FactorSpace& variables() const { return variable_space_; }
  /// The full point (factor units) at unit-cube coordinates u of the variables.
  Eigen::VectorXd point(const Eigen::VectorXd& u) const;

 private:
  FactorSpace factors_;
  FactorSpace variable_space_;
  std::vector<Eigen::Index> variable_columns_;
  Eigen::VectorXd base_point_;  ///< the fixed values; variables' entries are overwritten
};

}  // namespace dmls::optimizer
