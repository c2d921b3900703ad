#pragma once
// Polynomial response surfaces fitted by least squares.
//
// The classical design-of-experiments model: cheap, transparent (a table of coefficients) and
// honest about its error when the response really is smooth and low-order.

#include <Eigen/Core>
#include <Eigen/QR>
#include <string>
#include <vector>

#include "optimizer/polynomial_basis.hpp"
#include "optimizer/standardisation.hpp"
#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

/// One row of the coefficient table. Values are in response units per unit-cube coordinate.
struct Coefficient {
  std::string term{};     ///< "x1*x2"
  std::string factors{};  ///< "laser.power*laser.hatch"
  double value = 0.0;
  double standard_error = 0.0;
};

/// Goodness of fit; press and q2 come from the hat matrix (closed-form leave-one-out).
struct RegressionStatistics {
  double r2 = 0.0;
  double adjusted_r2 = 0.0;
  double press = 0.0;        ///< sum of squared leave-one-out residuals
  double q2 = 0.0;           ///< 1 - PRESS / total sum of squares
  double residual_sd = 0.0;  ///< sqrt(SSE / (n - p))
};

/// A linear, interaction or quadratic polynomial in the unit-cube coordinates, fitted to
/// standardised responses by a column-pivoting QR decomposition of the design matrix (never the
/// normal equations, whose condition number is the square).
class PolynomialSurface final : public Surrogate {
 public:
  /// Throws std::invalid_argument for too few points, a constant response, or a design that does
  /// not determine every coefficient.
  PolynomialSurface(TrainingData data, PolynomialDegree degree);
  static std::unique_ptr<PolynomialSurface> from_json(const nlohmann::json& record);

  std::string name() const override { return to_string(basis_.degree()); }
  const TrainingData& data() const override { return data_; }
  Eigen::VectorXd mean(const Eigen::MatrixXd& x) const override;
  Prediction predict(const Eigen::MatrixXd& x) const override;
  const Validation& leave_one_out() const override { return loo_; }
  std::unique_ptr<Surrogate> refit(TrainingData data) const override;
  nlohmann::json to_json() const override;

  const std::vector<Coefficient>& coefficients() const { return coefficients_; }
  const RegressionStatistics& statistics() const { return statistics_; }

 private:
  Validation closed_form_loo(const Eigen::VectorXd& residual, const Eigen::VectorXd& hat) const;
  void tabulate_coefficients();
  void compute_statistics(const Eigen::VectorXd& residual);

  TrainingData data_;
  PolynomialBasis basis_;
  Standardisation scale_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::VectorXd beta_;            ///< on standardised responses
  double residual_variance_ = 0.0;  ///< standardised, SSE / (n - p)
  Validation loo_;
  std::vector<Coefficient> coefficients_;
  RegressionStatistics statistics_;
};

}  // namespace dmls::optimizer
