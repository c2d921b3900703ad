#include "optimizer/polynomial_basis.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace dmls::optimizer {
namespace {

constexpr std::array<PolynomialDegree, 4> all_degrees = {
    PolynomialDegree::constant, PolynomialDegree::linear, PolynomialDegree::interactions,
    PolynomialDegree::quadratic};

}  // namespace

std::string to_string(PolynomialDegree degree) {
  switch (degree) {
    case PolynomialDegree::constant:
      return "constant";
    case PolynomialDegree::linear:
      return "linear";
    case PolynomialDegree::interactions:
      return "interactions";
    case PolynomialDegree::quadratic:
      return "quadratic";
  }
  throw std::logic_error("unhandled polynomial degree");
}

PolynomialDegree polynomial_degree_from_name(const std::string& name) {
  for (const PolynomialDegree degree : all_degrees) {
    if (to_string(degree) == name) return degree;
  }
  throw std::invalid_argument("unknown polynomial '" + name +
                              "'; use constant, linear, interactions or quadratic");
}

PolynomialBasis::PolynomialBasis(PolynomialDegree degree, Eigen::Index dimension)
    : degree_(degree), dimension_(dimension) {
  terms_.push_back({});
  if (degree == PolynomialDegree::constant) return;
  for (Eigen::Index i = 0; i < dimension; ++i) terms_.push_back({i, -1});
  if (degree == PolynomialDegree::linear) return;
  for (Eigen::Index i = 0; i < dimension; ++i) {
    for (Eigen::Index j = i + 1; j < dimension; ++j) terms_.push_back({i, j});
  }
  if (degree == PolynomialDegree::interactions) return;
  for (Eigen::Index i = 0; i < dimension; ++i) terms_.push_back({i, i});
}

Eigen::MatrixXd PolynomialBasis::evaluate(const Eigen::MatrixXd& points) const {
  Eigen::MatrixXd values = Eigen::MatrixXd::Ones(points.rows(), size());
  for (Eigen::Index k = 0; k < size(); ++k) {
    const Term& term = terms_[static_cast<std::size_t>(k)];
    if (term.first >= 0) values.col(k).array() *= points.col(term.first).array();
    if (term.second >= 0) values.col(k).array() *= points.col(term.second).array();
  }
  return values;
}

std::vector<std::string> PolynomialBasis::term_names() const {
  std::vector<std::string> variables;
  for (Eigen::Index i = 0; i < dimension_; ++i) {
    // Appending (rather than "x" + ...) avoids a GCC 12 -Wrestrict false positive.
    variables.emplace_back("x").append(std::to_string(i + 1));
  }
  return term_names(variables);
}

std::vector<std::string> PolynomialBasis::term_names(
    const std::vector<std::string>& variables) const {
  const auto variable = [&](Eigen::Index i) { return variables.at(static_cast<std::size_t>(i)); };
  std::vector<std::string> names;
  for (const Term& term : terms_) {
    if (term.first < 0) {
      names.emplace_back("1");
    } else if (term.second < 0) {
      names.push_back(variable(term.first));
    } else if (term.first == term.second) {
      names.push_back(variable(term.first) + "^2");
    } else {
      names.push_back(variable(term.first) + "*" + variable(term.second));
    }
  }
  return names;
}

}  // namespace dmls::optimizer
