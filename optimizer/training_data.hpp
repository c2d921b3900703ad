#pragma once
// The points and responses a surrogate is fitted to.
//
// The campaign hands over a table: one row of factor values per design point and the measured
// response. Checking it once here (sizes, finite values) lets every model assume clean data.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/factor_space.hpp"

namespace dmls::optimizer {

/// Design points x (n × d, factor units, row i is point i) with their responses y (n), on a named
/// factor space. Immutable; subset() and with() make new data for cross-validation and EGO.
class TrainingData {
 public:
  /// Throws std::invalid_argument for no points, mismatched sizes or non-finite values.
  TrainingData(FactorSpace space, Eigen::MatrixXd x, Eigen::VectorXd y);

  const FactorSpace& space() const { return space_; }
  Eigen::Index size() const { return y_.size(); }
  const Eigen::MatrixXd& x() const { return x_; }
  /// x mapped to the unit cube of the space.
  const Eigen::MatrixXd& cube_x() const { return cube_x_; }
  const Eigen::VectorXd& y() const { return y_; }

  /// The rows listed, in that order.
  TrainingData subset(const std::vector<Eigen::Index>& rows) const;
  /// These points and responses followed by the new ones.
  TrainingData with(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) const;

 private:
  FactorSpace space_;
  Eigen::MatrixXd x_;
  Eigen::MatrixXd cube_x_;
  Eigen::VectorXd y_;
};

/// Throws std::invalid_argument unless data has enough points for a model with this many
/// coefficients: one per coefficient, one to estimate the error and one to leave out.
void require_points_for(const TrainingData& data, Eigen::Index coefficients,
                        const std::string& model);

}  // namespace dmls::optimizer
