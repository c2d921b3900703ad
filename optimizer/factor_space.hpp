#pragma once
// The named factors of a design and their bounds.
//
// Every surrogate, search and sensitivity study refers to factors by name ("laser.hatch"), so the
// names travel with the bounds; the unit cube built from the bounds is what the numerics see.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/unit_cube.hpp"

namespace dmls::optimizer {

struct Factor {
  std::string name{};
  FactorBounds bounds{};
};

/// An ordered list of named factors with valid bounds and the unit cube over them. Column j of
/// every point matrix is factor j.
class FactorSpace {
 public:
  /// Throws std::invalid_argument for no factors, an empty or repeated name, or bad bounds.
  explicit FactorSpace(std::vector<Factor> factors);

  Eigen::Index dimension() const { return cube_.dimension(); }
  const std::vector<Factor>& factors() const { return factors_; }
  const Factor& factor(Eigen::Index j) const { return factors_[static_cast<std::size_t>(j)]; }
  std::vector<std::string> names() const;
  const UnitCube& cube() const { return cube_; }
  /// The column of the named factor; throws std::invalid_argument listing the factors if unknown.
  Eigen::Index index_of(const std::string& name) const;

 private:
  std::vector<Factor> factors_;
  UnitCube cube_;
};

}  // namespace dmls::optimizer
