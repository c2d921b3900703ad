#pragma once
// The particle-wall contact kernel: for one wall, every particle's touches of it.
//
// The kernel is instantiated per geometry type and per contact model, so its loop has no dispatch.
// A wall is a partner of infinite mass and radius: R* = r_i, m* = m_i. The wall's translation
// velocity enters the relative velocity; each particle adds its wall forces itself, so the sums
// are in a fixed order for any thread count. A wall held at a fixed temperature also conducts
// heat when the kernel is instantiated with conduction (see pair_kernel.hpp).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/contact/contact_coefficients.hpp"
#include "engine/contact/granular_model.hpp"
#include "engine/particles.hpp"
#include "engine/thermal/conductance.hpp"
#include "engine/wall_contacts.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

struct WallKernelResult {
  double worst_overlap = 0.0;    ///< relative to the radius
  bool slots_exhausted = false;  ///< more touches than the geometry declares or WallTouches holds
};

/// One wall as the kernel needs it: geometry, position and material.
template <class Geometry>
struct WallView {
  const Geometry& geometry;
  Vec3 offset;    ///< translation of the wall's frame
  Vec3 velocity;  ///< of the wall's material at the contact
  std::int32_t material = 0;
};

/// The heat a fixed-temperature wall exchanges, for the kernel instantiated with conduction.
struct WallConduction {
  double temperature = 0.0;  ///< K
  ConductanceModel model = ConductanceModel::contact_area;
  /// One entry per candidate, W from the wall into the particle (zero when not touching).
  std::vector<double>* flow = nullptr;
};

/// Adds the forces of one wall to the particles of [begin, end) among its `candidates` (those
/// that were within reach of it when the neighbour lists were built; each listed once,
/// ascending), whose contact history `history` holds, and with `conduct` its heat flows to their
/// Particles::heat_flow. `heat` is only read when `conduct`. Threads may run disjoint ranges at
/// once; the result covers the range.
template <class Model, bool conduct, class Geometry>
WallKernelResult add_wall_forces(Particles& p, const ContactTable& table, double dt,
                                 const WallView<Geometry>& wall,
                                 const std::vector<std::uint32_t>& candidates,
                                 WallContacts& history, const WallConduction& heat,
                                 std::size_t particles_begin, std::size_t particles_end) {
  double worst = 0.0;
  bool exhausted = false;
  const Geometry& g = wall.geometry;
  const auto first = std::lower_bound(candidates.begin(), candidates.end(), particles_begin);
  const auto last = std::lower_bound(first, candidates.end(), particles_end);
  const auto begin = static_cast<std::size_t>(first - candidates.begin());
  const auto end = static_cast<std::size_t>(last - candidates.begin());
  WallTouches touches;  // out of the loop: its construction zeroes all its items
  for (std::size_t c = begin; c < end; ++c) {
    const std::size_t i = candidates[c];
    const double r = p.radius[i];
    exhausted = !g.touch(p.position[i] - wall.offset, r, touches) || exhausted;
    double from_wall = 0.0;
    for (int t = 0; t < touches.count; ++t) {
      const WallTouch& touch = touches.items[t];
      const double overlap = r - touch.distance;
      if (overlap <= 0.0) continue;
      ContactKinematics q;
      q.normal = touch.normal;
      q.overlap = overlap;
      q.effective_radius = r;
      q.effective_mass = p.mass[i];
      q.relative_velocity = p.velocity[i] - wall.velocity;
      q.spin_sum = p.angular_velocity[i] * r;
      q.relative_spin = p.angular_velocity[i];
      Vec3 shear = history.previous(c, touch.feature);
      const ContactCoefficients& coefficients = table(p.material[i], wall.material);
      const ContactForce f = Model::evaluate(coefficients, q, dt, shear);
      exhausted = !history.record(c, touch.feature, shear) || exhausted;
      p.force[i] += f.force;
      p.torque[i] += cross(q.normal, f.tangential) * (-r) + f.rolling_torque;
      worst = std::max(worst, overlap / r);
      if constexpr (conduct) {
        const double length =
            wall_contact_length(heat.model, r, touch.distance, coefficients.overlap_scale);
        from_wall += coefficients.conductivity * length * (heat.temperature - p.temperature[i]);
      }
    }
    if constexpr (conduct) {
      p.heat_flow[i] += from_wall;
      (*heat.flow)[c] = from_wall;
    }
  }
  return {worst, exhausted};
}

}  // namespace dmls::engine
