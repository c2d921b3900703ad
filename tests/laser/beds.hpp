#pragma once
// Particle arrangements shared by the laser tests.

#include <cstddef>

#include "engine/particles.hpp"

namespace dmls::engine::laser_test {

inline void add_sphere(Particles& p, const Vec3& centre, double radius) {
  ParticleState s;
  s.position = centre;
  s.radius = radius;
  s.density = 7800.0;
  s.temperature = 300.0;
  p.add(s);
}

/// n x n touching spheres of radius r on a square lattice, centres at (r + 2 r i, r + 2 r j, z):
/// their discs cover pi / 4 of the square [0, 2 n r]^2.
inline Particles square_layer(std::size_t n, double r, double z) {
  Particles p;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      add_sphere(
          p,
          {r * (1.0 + 2.0 * static_cast<double>(i)), r * (1.0 + 2.0 * static_cast<double>(j)), z},
          r);
    }
  }
  return p;
}

}  // namespace dmls::engine::laser_test
