#pragma once
// Kriging (Gaussian-process regression) conditioned on training data with given hyperparameters.
//
// Kriging interpolates (or, with a nugget, smooths) the responses and says how uncertain it is
// between the points — what expected improvement and "how sure are we" need. Estimating the
// hyperparameters is fit_kriging's job (kriging_fit.hpp); this class only conditions on data.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "optimizer/generalised_least_squares.hpp"
#include "optimizer/kernel.hpp"
#include "optimizer/polynomial_basis.hpp"
#include "optimizer/standardisation.hpp"
#include "optimizer/surrogate.hpp"

namespace dmls::optimizer {

/// The kernel and trend of a kriging model.
struct KrigingForm {
  KernelKind kernel = KernelKind::matern52;
  PolynomialDegree trend = PolynomialDegree::constant;  ///< universal kriging when not constant
};

/// "kriging (matern52, constant trend)".
std::string to_string(const KrigingForm& form);

/// A kriging model's label: to_string(form), with ", nugget" when a nugget smooths noise of
/// unknown size and ", replicate noise" when the data's known noise is used, so that `auto`'s
/// candidates and the chosen model say how they treat noise.
std::string kriging_label(const KrigingForm& form, bool nugget, bool known_noise);

/// Covariance(x, x') = process_variance (k(x, x') + nugget [x = x']), plus the data's known noise
/// variance of each observation on the diagonal when there is one (stochastic kriging).
struct KrigingHyperparameters {
  Eigen::VectorXd length_scales{};  ///< per factor, in unit-cube coordinates
  double nugget = 0.0;              ///< noise variance over process variance
  double process_variance = 1.0;    ///< in response units squared
};

/// A kriging predictor: trend estimated by generalised least squares (re-estimated whenever the
/// data change), correlation from an anisotropic stationary kernel on the unit cube. When the data
/// carry known noise it is stochastic kriging (Ankenman, Nelson & Staum 2010, Operations Research
/// 58(2):371-382): the observations' covariance is process_variance (K + nugget I) + diag(noise),
/// so a point's mean is smoothed by exactly its own noise.
class Kriging final : public Surrogate {
 public:
  /// Throws std::invalid_argument for too few points, a constant response, bad hyperparameters
  /// or a correlation matrix singular beyond jitter.
  Kriging(TrainingData data, KrigingForm form, KrigingHyperparameters hyperparameters);
  static std::unique_ptr<Kriging> from_json(const nlohmann::json& record);

  std::string name() const override;
  const TrainingData& data() const override { return data_; }
  Eigen::VectorXd mean(const Eigen::MatrixXd& x) const override;
  /// sd is that of the noise-free response, including the trend's estimation uncertainty.
  /// noise_variance is that of one new run: process_variance × nugget, plus the data's pooled
  /// run variance when the noise is known.
  Prediction predict(const Eigen::MatrixXd& x) const override;
  /// Dubrule's closed form: residual alpha_i / Q_ii and variance sigma^2 / Q_ii, which with known
  /// noise predicts the held-out noisy observation (its own noise included in the variance).
  const Validation& leave_one_out() const override { return loo_; }
  std::unique_ptr<Surrogate> refit(TrainingData data) const override;
  nlohmann::json to_json() const override;

  const KrigingHyperparameters& hyperparameters() const { return hyperparameters_; }
  const KrigingForm& form() const { return form_; }
  /// Diagonal jitter the Cholesky factorisation needed, relative to the process variance.
  double jitter() const { return gls_.jitter(); }
  /// Log-likelihood of the standardised responses at these hyperparameters: profiled over the
  /// process variance when the noise is unknown, at the given process variance when it is known.
  double log_likelihood() const;

 private:
  Validation closed_form_loo() const;

  TrainingData data_;
  KrigingForm form_;
  KrigingHyperparameters hyperparameters_;
  PolynomialBasis basis_;
  Standardisation scale_;
  GeneralisedLeastSquares gls_;
  Validation loo_;
};

/// Throws std::invalid_argument unless data has enough points for kriging with this trend.
void require_points_for_kriging(const TrainingData& data, PolynomialDegree trend);

/// The GLS fit of standardised responses z at unit-cube points for given length-scales, nugget
/// and known noise of each observation over the process variance (empty: no known noise): the
/// work shared by conditioning and likelihood evaluation.
GeneralisedLeastSquares condition_kriging(KernelKind kernel, const Eigen::MatrixXd& cube_points,
                                          const Eigen::MatrixXd& trend, const Eigen::VectorXd& z,
                                          const Eigen::VectorXd& length_scales, double nugget,
                                          const Eigen::VectorXd& relative_noise);

}  // namespace dmls::optimizer
