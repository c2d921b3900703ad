#pragma once
// Balls around given points where EGO must not propose: around points whose evaluation failed,
// and, for noisy responses, around points already simulated or chosen.
//
// A failed point gives the model no value, so the model stays as uncertain there as before and
// the expected improvement, a deterministic function of the same data, is maximised at the same
// place: the next round would propose the point that just failed. Excluding a ball around every
// failed point makes each failure carve its neighbourhood out of the search, so a failing region
// shrinks the search space instead of absorbing every remaining round. With noise, a point next
// to one already simulated tells little more than a replicate would, so EGO keeps its proposals
// apart by the same means.

#include <Eigen/Core>

#include "optimizer/factor_space.hpp"

namespace dmls::optimizer {

/// Open balls of a fixed radius on the unit cube of all factors around the centres. Distances are
/// measured on the cube (log scales kept) so that every factor's range weighs alike, and over
/// every factor, fixed ones included: a point that failed with other fixed values does not
/// exclude this search's points unless those values are close too.
class BallExclusion {
 public:
  /// `centres`: one point per row, factor units; no rows excludes nothing. Throws
  /// std::invalid_argument for a column count other than the space's dimension, a non-finite
  /// coordinate or a negative or non-finite radius.
  BallExclusion(const FactorSpace& space, const Eigen::MatrixXd& centres, double radius);

  /// True when `point` (every factor, factor units) lies closer than the radius to a centre.
  bool excludes(const Eigen::VectorXd& point) const;

 private:
  UnitCube cube_;
  Eigen::MatrixXd centres_cube_;  ///< the centres on the unit cube, one per row
  double radius_ = 0.0;
};

}  // namespace dmls::optimizer
