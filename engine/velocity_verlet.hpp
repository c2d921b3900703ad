#pragma once
// The velocity-Verlet integration of a DemSystem's particles: the half kicks and the drift, and
// what they tell the system (the neighbour lists' state after the drift, the first particle that
// is not finite or too fast).
//
// DemSystem runs them inside its force pass, a block of particles at a time while the block is
// in cache: a block's second half kick follows its forces, and with it the next step's first half
// kick and drift (FirstHalfKick), so a step touches each particle's state once. The functions
// here are that per-particle arithmetic and nothing else; the blocks, the threads and the lists'
// upkeep stay with DemSystem. Inline, so that the pass that calls them compiles them into its
// loops.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/domain.hpp"
#include "engine/particles.hpp"
#include "engine/thermal/particle_heat.hpp"
#include "engine/vec3.hpp"

namespace dmls::engine {

/// How the neighbour lists stand after particles moved: flags, one per particle, that several
/// particles' states combine into with |. `near_stale`: a particle moved half the near skin, and
/// the near list is re-selected. `departed`: a particle left the domain, and the lists lose it
/// without a build. `stale`: a particle moved half the skin, and the lists are built anew, which
/// removes the departures too. A particle that left the domain is flagged `departed` only, since
/// where it went matters to no list once it is gone; the others' moves still flag `near_stale`.
enum class ListState { current = 0, near_stale = 1, departed = 2, stale = 4 };

inline bool has(int lists, ListState flag) {
  return (lists & static_cast<int>(flag)) != 0;
}

/// What an integration pass found: the lists' state after the drift (ListState flags) and the
/// first particles (by index) that were not finite or too fast (the particle count if none).
struct IntegrationCheck {
  int lists = 0;
  std::size_t first_not_finite = 0;
  std::size_t first_too_fast = 0;
};

/// The first half kick and the drift of one particle, and how the lists stand after it moved:
/// a ListState's value.
struct FirstHalfKick {
  Particles& p;
  const std::vector<Vec3>& built;     ///< positions at the neighbour list's build
  const std::vector<Vec3>& selected;  ///< positions at the near list's selection
  double dt;
  double limit;       ///< (skin / 2)^2
  double near_limit;  ///< (near skin / 2)^2
  const Domain& domain;

  [[gnu::always_inline]] int operator()(std::size_t i) const {
    const double h = 0.5 * dt;
    p.velocity[i] += p.force[i] * (h / p.mass[i]);
    p.angular_velocity[i] += p.torque[i] * (h / p.inertia[i]);
    p.position[i] += p.velocity[i] * dt;
    const ListState state = norm2(p.position[i] - built[i]) > limit ? ListState::stale
                            : !domain.contains(p.position[i])       ? ListState::departed
                            : norm2(p.position[i] - selected[i]) > near_limit
                                ? ListState::near_stale
                                : ListState::current;
    return static_cast<int>(state);
  }
};

/// Second half kick of particles [begin, end) with step `dt` (and, with `conduct`, the enthalpy
/// step of `heat` from the heat flows of the step's start: forward Euler); with `and_next` the
/// next step's first half kick and drift (`next`). A particle not finite or faster than
/// `max_speed` at the step's end is left as it is, not kicked on, and noted in `check` as a
/// step-by-step integration would name it (the first by index).
template <bool conduct, bool and_next>
[[gnu::always_inline]] inline void second_half_kick(Particles& p, std::size_t begin,
                                                    std::size_t end, double dt, double max_speed,
                                                    const ParticleHeat* heat,
                                                    const FirstHalfKick& next,
                                                    IntegrationCheck& check) {
  const double h = 0.5 * dt;
  const double speed_limit = max_speed * max_speed;
  for (std::size_t i = begin; i < end; ++i) {
    p.velocity[i] += p.force[i] * (h / p.mass[i]);
    p.angular_velocity[i] += p.torque[i] * (h / p.inertia[i]);
    if constexpr (conduct) heat->add_energy(p, i, p.heat_flow[i] * dt, dt);
    const double speed = norm2(p.velocity[i]);
    if (!(speed <= speed_limit)) {  // NaN fails every comparison, so it is caught here too
      if (!std::isfinite(norm2(p.position[i]) + speed)) {
        check.first_not_finite = std::min(check.first_not_finite, i);
      }
      check.first_too_fast = std::min(check.first_too_fast, i);
    } else if constexpr (and_next) {
      check.lists |= next(i);
    }
  }
}

/// Takes back the drift and first half kick of second_half_kick with `and_next` (to rounding),
/// so that a failed step is reported in its end state.
inline void undo_first_half_kick(Particles& p, double dt) {
  const double h = 0.5 * dt;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] -= p.velocity[i] * dt;
    p.velocity[i] -= p.force[i] * (h / p.mass[i]);
    p.angular_velocity[i] -= p.torque[i] * (h / p.inertia[i]);
  }
}

}  // namespace dmls::engine
