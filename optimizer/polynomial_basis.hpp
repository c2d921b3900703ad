#pragma once
// The terms of a low-order polynomial in d variables: the columns of a response surface's design
// matrix and of kriging's trend.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace dmls::optimizer {

enum class PolynomialDegree {
  constant,      ///< 1
  linear,        ///< 1, x_i
  interactions,  ///< 1, x_i, x_i x_j (i < j)
  quadratic,     ///< 1, x_i, x_i x_j (i < j), x_i^2
};

/// "constant", "linear", "interactions", "quadratic".
std::string to_string(PolynomialDegree degree);
/// The inverse of to_string; throws std::invalid_argument listing the names.
PolynomialDegree polynomial_degree_from_name(const std::string& name);

/// The ordered terms of a polynomial of some degree in d variables (unit-cube coordinates).
class PolynomialBasis {
 public:
  PolynomialBasis(PolynomialDegree degree, Eigen::Index dimension);

  PolynomialDegree degree() const { return degree_; }
  Eigen::Index size() const { return static_cast<Eigen::Index>(terms_.size()); }
  /// One row per point, one column per term.
  Eigen::MatrixXd evaluate(const Eigen::MatrixXd& points) const;
  /// "1", "x1", "x1*x2", "x1^2", ... with 1-based variable numbers.
  std::vector<std::string> term_names() const;
  /// The same terms written with these variable names: "laser.power*laser.hatch".
  std::vector<std::string> term_names(const std::vector<std::string>& variables) const;

 private:
  /// A product of at most two variables; -1 marks an absent factor.
  struct Term {
    Eigen::Index first = -1;
    Eigen::Index second = -1;
  };
  PolynomialDegree degree_;
  Eigen::Index dimension_;
  std::vector<Term> terms_;
};

}  // namespace dmls::optimizer
