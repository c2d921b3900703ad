#pragma once
// How deep each particle lies below the local surface of the bed.
//
// A recoated bed is not flat to within a particle: its surface height varies by a radius or so
// from place to place, and a stray particle may rest on top. Measuring depth from one global
// height would then miss most of the surface, so the height is taken locally: the bed is divided
// into square columns of side `column` (a particle diameter is the natural choice), the surface
// height of a column is the highest particle top in it and its eight neighbours, and a particle's
// depth is that height minus the height of its centre. A surface particle has a depth of about
// its radius.

#include <vector>

#include "engine/particles.hpp"

namespace dmls::engine {

/// Per particle, m. Throws std::invalid_argument when `column` is not positive.
std::vector<double> depth_below_surface(const Particles& particles, double column);

}  // namespace dmls::engine
