#include "unit_cube.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dmls::optimizer {

void check_bounds(const FactorBounds& bounds) {
  if (!std::isfinite(bounds.min) || !std::isfinite(bounds.max)) {
    throw std::invalid_argument("bounds must be finite");
  }
  if (!(bounds.min < bounds.max)) throw std::invalid_argument("min must be below max");
  if (bounds.log_scale && bounds.min <= 0.0) {
    throw std::invalid_argument("a log scale needs positive bounds");
  }
}

UnitCube::UnitCube(std::vector<FactorBounds> bounds) : bounds_(std::move(bounds)) {
  for (std::size_t i = 0; i < bounds_.size(); ++i) {
    try {
      check_bounds(bounds_[i]);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("factor " + std::to_string(i) + ": " + error.what());
    }
  }
}

double UnitCube::lower(std::size_t factor) const {
  const FactorBounds& b = bounds_[factor];
  return b.log_scale ? std::log(b.min) : b.min;
}

double UnitCube::span(std::size_t factor) const {
  const FactorBounds& b = bounds_[factor];
  return b.log_scale ? std::log(b.max) - std::log(b.min) : b.max - b.min;
}

Eigen::MatrixXd UnitCube::to_cube(const Eigen::MatrixXd& points) const {
  if (points.cols() != dimension()) throw std::invalid_argument("points have the wrong dimension");
  Eigen::MatrixXd cube(points.rows(), points.cols());
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    const auto factor = static_cast<std::size_t>(j);
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      const double value = bounds_[factor].log_scale ? std::log(points(i, j)) : points(i, j);
      cube(i, j) = (value - lower(factor)) / span(factor);
    }
  }
  return cube;
}

Eigen::MatrixXd UnitCube::from_cube(const Eigen::MatrixXd& cube_points) const {
  if (cube_points.cols() != dimension()) {
    throw std::invalid_argument("points have the wrong dimension");
  }
  Eigen::MatrixXd points(cube_points.rows(), cube_points.cols());
  for (Eigen::Index j = 0; j < cube_points.cols(); ++j) {
    const auto factor = static_cast<std::size_t>(j);
    for (Eigen::Index i = 0; i < cube_points.rows(); ++i) {
      const double value = lower(factor) + cube_points(i, j) * span(factor);
      points(i, j) = bounds_[factor].log_scale ? std::exp(value) : value;
    }
  }
  return points;
}

}  // namespace dmls::optimizer
