#pragma once
// The walls of the powder bed at one layer: build plate, side walls, and the recoater's far wall.
//
// The plate is a rectangle at z = 0 over the bed, held at the plate temperature; the side walls
// at x = 0, y = 0 and y = width are unbounded planes (the pour can heap above them). The far wall
// at x = length depends on the stage: during deposition it is a plane too (a gate keeping the
// heap over the bed); during recoating it is a rectangle reaching only up to the layer height,
// so that the blade pushes the excess powder over it, off the bed and out of the domain. Its top
// stands `edge_clearance` below the layer height. The blade's lower front edge passes over the
// far wall's top edge; where it is right above it the two edges are `edge_clearance` apart, and a
// particle caught between them on the line joining them is squeezed from opposite sides (its
// overlap grows as the blade moves on, up to the blow-up guard). A clearance of the largest
// diameter leaves room for every particle there. A layer no higher than the clearance has no far
// wall: the plate's end is the edge the powder falls over.

#include <vector>

#include "engine/dem_system.hpp"
#include "engine/process/process_spec.hpp"
#include "engine/walls/wall.hpp"

namespace dmls::engine {

enum class FarWall { gate, overflow_edge };

std::vector<Wall> bed_walls(const BedSpec& bed, double layer_top, FarWall far,
                            double edge_clearance = 0.0);

/// How long the recoater blade takes to carry its front from x = 0 past the far wall (by three
/// diameters, so that the powder it pushed has dropped over the edge).
double recoat_sweep_time(const BedSpec& bed, double max_diameter, double blade_speed);

/// The bed's walls during recoating, the blade last: an obstacle box whose bottom is at the layer
/// height, moving at `blade_speed` along x and removed after the sweep; the far wall is an
/// overflow edge the largest diameter below the layer height (see above).
std::vector<Wall> recoat_walls(const BedSpec& bed, double layer_top, double max_diameter,
                               double blade_speed);

/// The region particles may occupy: a little beyond the walls, so that a particle leaving it
/// (escaping through a gap) is removed and counted. With an overflow edge it ends at the far
/// wall: a particle whose centre passed the edge has been swept off the bed (left there, it could
/// come to rest on the edge's rim, beyond the next layer's gate).
Domain bed_domain(const BedSpec& bed, double max_diameter, FarWall far);

}  // namespace dmls::engine
