#pragma once
// The stability bound of explicit conduction coupled with the mechanics: forward Euler on each
// particle's enthalpy is stable while dt <= m c_min / sum(h) for every particle. Contacts change
// between neighbour-list builds, so each listed pair and each candidate of a fixed-temperature
// wall counts with the conductance it would have at the deepest overlap it can reach before the
// next build: its overlap now plus the skin (each particle moves at most half of it), capped by
// the overlap guard (beyond which the run stops anyway).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/contact/contact_coefficients.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particles.hpp"
#include "engine/thermal/conductance.hpp"
#include "engine/thermal/particle_heat.hpp"
#include "engine/walls/wall.hpp"

namespace dmls::engine {

/// A wall at a fixed temperature, where it is now, and the particles that may touch it.
struct ConductingWall {
  const Wall* wall = nullptr;
  Vec3 offset;
  const std::vector<std::uint32_t>* candidates = nullptr;
};

struct ConductionLimit {
  double time_step = std::numeric_limits<double>::infinity();  ///< the largest stable step, s
  std::size_t critical = 0;  ///< the particle (index) that sets it
};

/// The bound for the particles `p`, their listed pairs (within `pairs.skin()`), the walls and
/// the overlap guard `guard` (a fraction of the smaller radius).
ConductionLimit conduction_limit(const Particles& p, const NeighborList& pairs,
                                 const ContactTable& table, ConductanceModel model, double guard,
                                 const std::vector<ConductingWall>& walls,
                                 const ParticleHeat& heat);

}  // namespace dmls::engine
