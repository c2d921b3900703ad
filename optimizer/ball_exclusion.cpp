#include "optimizer/ball_exclusion.hpp"

#include <cmath>
#include <stdexcept>

namespace dmls::optimizer {

BallExclusion::BallExclusion(const FactorSpace& space, const Eigen::MatrixXd& centres,
                             double radius)
    : cube_(space.cube()), radius_(radius) {
  if (!(radius >= 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("the radius excluded around points must be finite and >= 0");
  }
  if (centres.rows() == 0) return;
  if (centres.cols() != space.dimension() || !centres.allFinite()) {
    throw std::invalid_argument("excluded points need one finite value per factor");
  }
  centres_cube_ = cube_.to_cube(centres);
}

bool BallExclusion::excludes(const Eigen::VectorXd& point) const {
  if (centres_cube_.rows() == 0) return false;
  const Eigen::RowVectorXd u = cube_.to_cube(point.transpose());
  const double closest = (centres_cube_.rowwise() - u).rowwise().squaredNorm().minCoeff();
  return closest < radius_ * radius_;
}

}  // namespace dmls::optimizer
