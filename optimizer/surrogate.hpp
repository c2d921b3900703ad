#pragma once
// The common face of every response model: predict with uncertainty, validate, save.
//
// The campaign layer fits, compares, optimises and saves models without knowing their kind; a
// virtual call per batch of points costs nothing next to the work inside.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "optimizer/training_data.hpp"
#include "optimizer/validation.hpp"

namespace dmls::optimizer {

/// Predictions at a batch of points.
struct Prediction {
  Eigen::VectorXd mean{};
  Eigen::VectorXd sd{};         ///< of the mean: the model's own uncertainty
  double noise_variance = 0.0;  ///< of a new observation around the mean (0 for interpolators)
};

/// A response model fitted to TrainingData. Points are rows in factor units. Implementations are
/// immutable once constructed.
class Surrogate {
 public:
  virtual ~Surrogate() = default;

  /// A short label such as "quadratic" or "kriging (matern52, constant trend)".
  virtual std::string name() const = 0;
  virtual const TrainingData& data() const = 0;
  /// The predicted mean only: the fast path for optimisation and sensitivity.
  virtual Eigen::VectorXd mean(const Eigen::MatrixXd& x) const = 0;
  virtual Prediction predict(const Eigen::MatrixXd& x) const = 0;
  /// Closed-form leave-one-out validation of the training points.
  virtual const Validation& leave_one_out() const = 0;
  /// The same model with its hyperparameters kept, fitted to other data (EGO's believer points,
  /// brute-force cross-validation).
  virtual std::unique_ptr<Surrogate> refit(TrainingData data) const = 0;
  /// The surrogate.json record; surrogate_from_json (surrogate_json.hpp) reads it back.
  virtual nlohmann::json to_json() const = 0;
};

/// A response at a batch of points (rows, factor units): a surrogate's mean or a known function.
using BatchFunction = std::function<Eigen::VectorXd(const Eigen::MatrixXd&)>;

/// Fits a model to data, hyperparameters included.
using SurrogateFactory = std::function<std::unique_ptr<Surrogate>(const TrainingData&)>;

}  // namespace dmls::optimizer
