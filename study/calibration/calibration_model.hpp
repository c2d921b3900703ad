#pragma once
// The observations as functions of the parameters, through the surrogates of the design.
//
// Each observation is the surrogate's mean of its response at (parameters, its setting) — or the
// ratio of two such means — with an sd: that of one new simulation (the model's uncertainty and
// the bed-to-bed noise), propagated to first order for a ratio. The residual of a row is
// (prediction - measured) / sqrt(u² + sd²): the measurement's uncertainty and the model's
// together, so an imprecise surrogate cannot buy a good fit. The posterior is the Gaussian
// likelihood of the rows that are not held out times the parameters' priors.

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calibration/calibration_plan.hpp"
#include "calibration/calibration_settings.hpp"
#include "optimizer/surrogate.hpp"

namespace dmls::calibration {

struct RowPrediction {
  double mean = 0.0;
  double sd = 0.0;  ///< of one simulation (model and noise)
};

class CalibrationModel {
 public:
  /// `surrogates` by response name, over the plan's factors. Throws std::invalid_argument when
  /// an observed response has none.
  CalibrationModel(const CalibrationSettings& settings, const CalibrationPlan& plan,
                   std::map<std::string, std::shared_ptr<const optimizer::Surrogate>> surrogates);

  RowPrediction predict(const Observation& row, const Eigen::VectorXd& theta) const;
  /// The standardised residual of every row that is not held out, in row order.
  Eigen::VectorXd residuals(const Eigen::VectorXd& theta) const;
  /// log likelihood of the fitted rows + log prior; -infinity outside the bounds.
  double log_posterior(const Eigen::VectorXd& theta) const;
  /// The rows that are fitted (not held out).
  const std::vector<const Observation*>& fitted() const { return fitted_; }

 private:
  RowPrediction at(const std::string& response, const Eigen::VectorXd& theta,
                   std::size_t setting) const;
  /// The plan's index of each row's setting (and reference), by row - 1: found once, not at
  /// every evaluation of the least squares and the chains.
  struct RowSettings {
    std::size_t at = 0;
    std::optional<std::size_t> reference{};
  };

  const CalibrationSettings& settings_;
  const CalibrationPlan& plan_;
  std::map<std::string, std::shared_ptr<const optimizer::Surrogate>> surrogates_;
  std::vector<const Observation*> fitted_;
  std::vector<RowSettings> row_settings_;
};

}  // namespace dmls::calibration
