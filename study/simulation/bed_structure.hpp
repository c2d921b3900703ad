#pragma once
// The structure of a powder layer as the recoater leaves it: how densely it packs, how many
// neighbours each particle touches, how rough its top is and which sizes stayed. These are the
// statistics a change to how beds are made (a faster pour, a shorter settle) must keep within
// the spread between replicate beds (docs/performance.md, "Beds at the engine's rate").
//
// The side walls order the particles next to them, so everything but the sizes is measured in
// the interior: the bed less a band of one largest diameter along each side wall, a particle
// belonging to it when its centre lies there seen from above.

#include <cstddef>
#include <optional>

#include "engine/particles.hpp"
#include "engine/process/process_spec.hpp"

namespace dmls::simulation {

struct BedStructure {
  std::size_t particles = 0;  ///< in the whole bed
  /// Solid volume between the plate (z = 0) and the layer's top, over that slab's volume, in
  /// the interior: each interior particle counts with the part of its sphere inside the slab.
  double solid_fraction = 0.0;
  /// Particle-particle contacts (centres no farther apart than the radii's sum) per interior
  /// particle; contacts with walls and the plate are not counted.
  double coordination_number = 0.0;
  /// Root-mean-square deviation of the top surface's height from its mean, m: the top of the
  /// highest particle in each square cell of one mean diameter over the interior, cells with
  /// no particle left out.
  double surface_roughness = 0.0;
  double mean_surface_height = 0.0;  ///< m, the mean of those heights
  /// Diameters by number, m: the mean and the 10th, 50th and 90th percentiles (the smallest
  /// diameter that at least that share of the particles does not exceed).
  double mean_diameter = 0.0;
  double d10 = 0.0;
  double d50 = 0.0;
  double d90 = 0.0;
};

/// The structure of the bed `p` on `bed` whose top layer ends at `layer_top` (m above the plate);
/// none for a bed narrower than two of its largest particles, which has no interior to measure
/// (the run goes on without it). Throws std::invalid_argument for an empty bed.
std::optional<BedStructure> bed_structure(const engine::Particles& p, const engine::BedSpec& bed,
                                          double layer_top);

}  // namespace dmls::simulation
