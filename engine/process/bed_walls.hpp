#pragma once
// The walls of the powder bed at one layer: build plate, side walls, and the far wall.
//
// The plate is a rectangle at z = 0 over the bed, held at the plate temperature; the side walls
// at x = 0, y = 0 and y = width are unbounded planes (the pour can heap above them). The far wall
// at x = length is an overflow edge: a rectangle whose top stands the largest particle diameter
// below the layer height, so that the recoater blade (its lower edge at the layer height) pushes
// the excess powder over it, off the bed and out of the domain. That clearance matters: where the
// blade's lower front edge is right above the overflow edge the two are the clearance apart, and
// a particle caught between them on the line joining them is squeezed from opposite sides (with
// half a diameter its overlap grew to the blow-up guard); a diameter leaves room for every
// particle. A layer no higher than that has no overflow edge: the plate's end is the edge.
//
// During deposition a gate (a plane) stands a largest radius beyond the overflow edge and keeps
// the heap over the bed. Not at the edge's face: there it would push the particles that touch the
// face a second time; and a particle resting on the rim above it would overlap it, were the recoat
// not removing those. The gap of a radius between the two holds no particle of more than half the
// largest diameter (smaller ones of a wide size distribution that drop into it leave the domain
// below and are counted as removed). Without an edge the gate stands at the plate's end, leaving
// no gap: the recoat removed everything reaching past it.

#include <vector>

#include "engine/dem_system.hpp"
#include "engine/process/process_spec.hpp"
#include "engine/walls/wall.hpp"

namespace dmls::engine {

enum class FarWall { gate, overflow_edge };

/// The plate, the side walls, the overflow edge and, with `FarWall::gate`, the gate beyond it.
std::vector<Wall> bed_walls(const BedSpec& bed, double layer_top, double max_diameter, FarWall far);

/// The particles resting on the overflow edge's rim: above its top (the plate's, without an
/// edge) and reaching past the far wall's plane. They are off the bed, and the next layer's
/// taller edge would cut through them; the recoat removes them when the powder has settled.
std::vector<bool> on_the_overflow_rim(const Particles& particles, const BedSpec& bed,
                                      double layer_top, double max_diameter);

/// How long the recoater blade takes to carry its lower edge past the far wall (by three
/// diameters, so that the powder it pushed has dropped over the edge). The straight blade's lower
/// edge starts at x = 0; that of `blade_mesh` (the frontmost of its lowest points, in the blade's
/// frame of MeshWallSpec) as far behind as it lies behind the mesh's front.
double recoat_sweep_time(const BedSpec& bed, double max_diameter, double blade_speed,
                         const TriangleMesh* blade_mesh = nullptr);

/// The bed's walls during recoating, the blade last: an obstacle box whose bottom is at the layer
/// height, or `blade_mesh` (in the blade's frame, MeshWallSpec) with its lower edge there, moving
/// at `blade_speed` along x and removed after the sweep; the far wall is an overflow edge (see
/// above).
std::vector<Wall> recoat_walls(const BedSpec& bed, double layer_top, double max_diameter,
                               double blade_speed, const TriangleMesh* blade_mesh = nullptr);

/// The particles that overlap one of `walls` (by more than 1e-9 of their radius): a pour that
/// does not know a fixture in the bed places some inside it.
std::vector<bool> inside_walls(const Particles& particles, const std::vector<Wall>& walls);

/// Appends the input's fixed mesh walls (MeshWallSpec), with the bed's wall material, to `walls`.
void add_fixed_mesh_walls(const ProcessSpec& spec, std::vector<Wall>& walls);

/// The input's blade mesh, or nullptr when the recoater's blade is the straight one.
const TriangleMesh* blade_mesh(const ProcessSpec& spec);

/// The region particles may occupy: a little beyond the walls, so that a particle leaving it
/// (escaping through a gap) is removed and counted. With an overflow edge it ends at the far
/// wall: a particle whose centre passed the edge has been swept off the bed (left there, it could
/// come to rest on the edge's rim, beyond the next layer's gate).
Domain bed_domain(const BedSpec& bed, double max_diameter, FarWall far);

}  // namespace dmls::engine
