#include "optimizer/training_data.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dmls::optimizer {
namespace {

void check_shapes(const FactorSpace& space, const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  if (y.size() == 0) throw std::invalid_argument("no training points: a surrogate needs data");
  if (x.rows() != y.size()) {
    throw std::invalid_argument("x has " + std::to_string(x.rows()) + " rows but y has " +
                                std::to_string(y.size()) + " values; give one response per point");
  }
  if (x.cols() != space.dimension()) {
    throw std::invalid_argument("x has " + std::to_string(x.cols()) + " columns but there are " +
                                std::to_string(space.dimension()) +
                                " factors; give one column per factor");
  }
}

void check_finite(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!x.row(i).allFinite()) {
      throw std::invalid_argument("point " + std::to_string(i) +
                                  " has a non-finite factor value; fix or drop that point");
    }
    if (!std::isfinite(y(i))) {
      throw std::invalid_argument("the response of point " + std::to_string(i) +
                                  " is not finite; drop failed points before fitting");
    }
  }
}

void check_noise(const Eigen::VectorXd& y, const Eigen::VectorXd& noise_variance,
                 const Eigen::VectorXd& replicates) {
  if (noise_variance.size() != y.size() || replicates.size() != y.size()) {
    throw std::invalid_argument(
        "give one noise variance and one replicate count per response: got " +
        std::to_string(noise_variance.size()) + " and " + std::to_string(replicates.size()) +
        " for " + std::to_string(y.size()) + " responses");
  }
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!std::isfinite(noise_variance(i)) || noise_variance(i) < 0.0) {
      throw std::invalid_argument("the noise variance of point " + std::to_string(i) +
                                  " must be finite and >= 0");
    }
    if (!std::isfinite(replicates(i)) || replicates(i) < 1.0) {
      throw std::invalid_argument("point " + std::to_string(i) +
                                  " needs a finite replicate count of at least 1");
    }
  }
}

}  // namespace

TrainingData::TrainingData(FactorSpace space, Eigen::MatrixXd x, Eigen::VectorXd y)
    : space_(std::move(space)), x_(std::move(x)), y_(std::move(y)) {
  check_shapes(space_, x_, y_);
  check_finite(x_, y_);
  cube_x_ = space_.cube().to_cube(x_);
  if (!cube_x_.allFinite()) {
    throw std::invalid_argument("a point has a non-positive value of a log-scale factor");
  }
  replicates_ = Eigen::VectorXd::Ones(y_.size());
}

TrainingData::TrainingData(FactorSpace space, Eigen::MatrixXd x, Eigen::VectorXd y,
                           Eigen::VectorXd noise_variance, Eigen::VectorXd replicates)
    : TrainingData(std::move(space), std::move(x), std::move(y)) {
  check_noise(y_, noise_variance, replicates);
  noise_variance_ = std::move(noise_variance);
  replicates_ = std::move(replicates);
}

double TrainingData::pooled_run_variance() const {
  if (!has_noise()) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::ArrayXd run_variance = replicates_.array() * noise_variance_.array();
  const Eigen::ArrayXd dof = replicates_.array() - 1.0;
  const double total_dof = dof.sum();
  if (!(total_dof > 0.0)) return run_variance.mean();
  return (dof * run_variance).sum() / total_dof;
}

TrainingData TrainingData::subset(const std::vector<Eigen::Index>& rows) const {
  const auto count = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd x(count, x_.cols());
  Eigen::VectorXd y(count);
  Eigen::VectorXd noise_variance(has_noise() ? count : 0);
  Eigen::VectorXd replicates(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const Eigen::Index row = rows[static_cast<std::size_t>(k)];
    if (row < 0 || row >= size()) throw std::out_of_range("training row out of range");
    x.row(k) = x_.row(row);
    y(k) = y_(row);
    replicates(k) = replicates_(row);
    if (has_noise()) noise_variance(k) = noise_variance_(row);
  }
  if (!has_noise()) return TrainingData(space_, std::move(x), std::move(y));
  return TrainingData(space_, std::move(x), std::move(y), std::move(noise_variance),
                      std::move(replicates));
}

TrainingData TrainingData::with(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) const {
  if (x.cols() != x_.cols()) throw std::invalid_argument("new points have the wrong dimension");
  if (x.rows() != y.size()) throw std::invalid_argument("give one response per new point");
  Eigen::MatrixXd all_x(x_.rows() + x.rows(), x_.cols());
  Eigen::VectorXd all_y(y_.size() + y.size());
  all_x << x_, x;
  all_y << y_, y;
  if (!has_noise()) return TrainingData(space_, std::move(all_x), std::move(all_y));
  Eigen::VectorXd all_noise(all_y.size());
  Eigen::VectorXd all_replicates(all_y.size());
  all_noise << noise_variance_, Eigen::VectorXd::Constant(y.size(), pooled_run_variance());
  all_replicates << replicates_, Eigen::VectorXd::Ones(y.size());
  return TrainingData(space_, std::move(all_x), std::move(all_y), std::move(all_noise),
                      std::move(all_replicates));
}

void require_points_for(const TrainingData& data, Eigen::Index coefficients,
                        const std::string& model) {
  const Eigen::Index needed = coefficients + 2;
  if (data.size() >= needed) return;
  throw std::invalid_argument(
      "the " + model + " model has " + std::to_string(coefficients) +
      " coefficients and needs at least " + std::to_string(needed) +
      " points (one per coefficient, one to estimate its error, one to leave out), but there are " +
      std::to_string(data.size()) + "; add points or choose a smaller model");
}

}  // namespace dmls::optimizer
