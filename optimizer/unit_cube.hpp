#pragma once
// The map between a design's factor space and the unit cube [0, 1]^d.
//
// Surrogates and designs work on the unit cube so that factors of very different magnitude
// (300 W, 0.8 m/s, 1e-4 m) weigh alike. A factor may be on a log scale, in which case equal
// steps in the cube are equal ratios of the factor.

#include <Eigen/Core>
#include <vector>

namespace dmls::optimizer {

struct FactorBounds {
  double min = 0.0;
  double max = 1.0;
  bool log_scale = false;
};

/// Throws std::invalid_argument (naming the problem, not the factor) for bounds that cannot span
/// a cube axis: not finite, min >= max, or a non-positive bound on a log scale.
void check_bounds(const FactorBounds& bounds);

class UnitCube {
 public:
  /// Throws std::invalid_argument for min >= max or a non-positive bound on a log scale.
  explicit UnitCube(std::vector<FactorBounds> bounds);

  Eigen::Index dimension() const { return static_cast<Eigen::Index>(bounds_.size()); }
  const std::vector<FactorBounds>& bounds() const { return bounds_; }
  /// Factor values (one point per row) to unit-cube coordinates.
  Eigen::MatrixXd to_cube(const Eigen::MatrixXd& points) const;
  /// Unit-cube coordinates (one point per row) to factor values.
  Eigen::MatrixXd from_cube(const Eigen::MatrixXd& cube_points) const;

 private:
  double lower(std::size_t factor) const;
  double span(std::size_t factor) const;
  std::vector<FactorBounds> bounds_;
};

}  // namespace dmls::optimizer
