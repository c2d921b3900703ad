#pragma once
// The mechanical energy of a granular system, for conservation checks: kinetic (translational
// and rotational), gravitational, and what the contacts' springs hold, as the contact model
// itself defines it (GranularModel::elastic_energy), so that nothing here knows a formula of
// Hertz or Hooke.

#include <cstdint>
#include <vector>

#include "engine/contact/contact_coefficients.hpp"
#include "engine/contact/granular_model.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particles.hpp"
#include "engine/vec3.hpp"

namespace dmls::engine {

struct EnergyBudget {
  double translational = 0.0;
  double rotational = 0.0;
  double gravitational = 0.0;  ///< -m g.x relative to the origin
  double elastic = 0.0;        ///< stored in the contacts' normal and tangential springs
  double total() const { return translational + rotational + gravitational + elastic; }
};

/// One particle's contact with a wall: the wall's material, the overlap and the shear spring.
struct WallSpring {
  std::uint32_t particle = 0;
  std::int32_t wall_material = 0;
  double overlap = 0.0;
  Vec3 shear;
};

/// The energy of `p` under `gravity`, with the pairs of `pairs` that overlap (their shear
/// history in the list) and the wall contacts `walls`, under `model`.
EnergyBudget energy_budget(const Particles& p, const Vec3& gravity, const NeighborList& pairs,
                           const ContactTable& table, const ContactModel& model,
                           const std::vector<WallSpring>& walls);

}  // namespace dmls::engine
