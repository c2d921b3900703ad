#include "optimizer/search_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace dmls::optimizer {
namespace {

bool inside(const FactorBounds& bounds, double value) {
  return bounds.min <= value && value <= bounds.max;
}

std::string range(const FactorBounds& bounds) {
  std::ostringstream text;
  text << "[" << bounds.min << ", " << bounds.max << "]";
  return text.str();
}

Factor variable(const FactorSpace& factors, const std::string& name,
                const std::map<std::string, Interval>& narrowed) {
  Factor factor = factors.factor(factors.index_of(name));
  const auto found = narrowed.find(name);
  if (found == narrowed.end()) return factor;
  const Interval& interval = found->second;
  if (!inside(factor.bounds, interval.min) || !inside(factor.bounds, interval.max)) {
    throw std::invalid_argument("the narrowed bounds of '" + name + "' leave its design range " +
                                range(factor.bounds) + "; narrow within it");
  }
  factor.bounds.min = interval.min;
  factor.bounds.max = interval.max;
  return factor;
}

std::vector<Factor> variable_factors(const FactorSpace& factors,
                                     const std::vector<std::string>& variables,
                                     const std::map<std::string, Interval>& narrowed) {
  if (variables.empty()) throw std::invalid_argument("an optimisation needs at least one variable");
  for (const auto& [name, interval] : narrowed) {
    if (std::find(variables.begin(), variables.end(), name) == variables.end()) {
      throw std::invalid_argument("bounds are narrowed for '" + name +
                                  "', which is not a variable; make it one or drop the bounds");
    }
  }
  std::vector<Factor> list;
  for (const std::string& name : variables) list.push_back(variable(factors, name, narrowed));
  return list;
}

}  // namespace

SearchSpace::SearchSpace(FactorSpace factors, std::vector<std::string> variables,
                         std::map<std::string, double> fixed,
                         std::map<std::string, Interval> narrowed)
    : factors_(std::move(factors)),
      variable_space_(variable_factors(factors_, variables, narrowed)),
      base_point_(Eigen::VectorXd::Constant(factors_.dimension(),
                                            std::numeric_limits<double>::quiet_NaN())) {
  for (const std::string& name : variables) variable_columns_.push_back(factors_.index_of(name));
  for (const auto& [name, value] : fixed) {
    const Eigen::Index column = factors_.index_of(name);
    if (std::find(variables.begin(), variables.end(), name) != variables.end()) {
      throw std::invalid_argument("'" + name + "' is both a variable and fixed; choose one");
    }
    if (!inside(factors_.factor(column).bounds, value)) {
      std::ostringstream message;
      message << "the fixed value " << value << " of '" << name
              << "' lies outside its design range " << range(factors_.factor(column).bounds)
              << ", where the surrogate would extrapolate";
      throw std::invalid_argument(message.str());
    }
    base_point_(column) = value;
  }
  for (const Eigen::Index column : variable_columns_) base_point_(column) = 0.0;
  for (Eigen::Index j = 0; j < factors_.dimension(); ++j) {
    if (std::isnan(base_point_(j))) {
      throw std::invalid_argument("factor '" + factors_.factor(j).name +
                                  "' is neither a variable nor fixed; give it a value or make it a "
                                  "variable");
    }
  }
}

SearchSpace SearchSpace::whole(FactorSpace factors) {
  std::vector<std::string> names = factors.names();
  return SearchSpace(std::move(factors), std::move(names));
}

Eigen::VectorXd SearchSpace::point(const Eigen::VectorXd& u) const {
  const Eigen::VectorXd values = variable_space_.cube().from_cube(u.transpose()).transpose();
  Eigen::VectorXd full = base_point_;
  for (std::size_t k = 0; k < variable_columns_.size(); ++k) {
    full(variable_columns_[k]) = values(static_cast<Eigen::Index>(k));
  }
  return full;
}

}  // namespace dmls::optimizer
