#include "optimizer/factor_space.hpp"

#include <algorithm>
#include <stdexcept>

namespace dmls::optimizer {
namespace {

std::vector<FactorBounds> checked_bounds(const std::vector<Factor>& factors) {
  if (factors.empty()) throw std::invalid_argument("a factor space needs at least one factor");
  std::vector<FactorBounds> bounds;
  for (const Factor& factor : factors) {
    if (factor.name.empty()) throw std::invalid_argument("every factor needs a name");
    const auto same_name = [&](const Factor& other) { return other.name == factor.name; };
    if (std::count_if(factors.begin(), factors.end(), same_name) > 1) {
      throw std::invalid_argument("factor '" + factor.name + "' is listed twice");
    }
    try {
      check_bounds(factor.bounds);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("factor '" + factor.name + "': " + error.what());
    }
    bounds.push_back(factor.bounds);
  }
  return bounds;
}

}  // namespace

FactorSpace::FactorSpace(std::vector<Factor> factors)
    : factors_(std::move(factors)), cube_(checked_bounds(factors_)) {}

std::vector<std::string> FactorSpace::names() const {
  std::vector<std::string> names;
  for (const Factor& factor : factors_) names.push_back(factor.name);
  return names;
}

Eigen::Index FactorSpace::index_of(const std::string& name) const {
  for (std::size_t j = 0; j < factors_.size(); ++j) {
    if (factors_[j].name == name) return static_cast<Eigen::Index>(j);
  }
  std::string known;
  for (const Factor& factor : factors_) known += (known.empty() ? "" : ", ") + factor.name;
  throw std::invalid_argument("'" + name + "' is not a factor; the factors are: " + known);
}

}  // namespace dmls::optimizer
