#include "bed_walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dmls::engine {

namespace {

/// The height of the overflow edge's top (zero or less: no edge).
double overflow_edge_height(double layer_top, double max_diameter) {
  return layer_top - max_diameter;
}

}  // namespace

std::vector<Wall> bed_walls(const BedSpec& bed, double layer_top, double max_diameter,
                            FarWall far) {
  const double l = bed.length;
  const double w = bed.width;
  std::vector<Wall> walls;
  const auto add = [&](WallGeometry geometry) {
    Wall wall{.geometry = std::move(geometry)};
    wall.material = bed.wall_material;
    walls.push_back(std::move(wall));
  };
  add(RectangleWall({0.5 * l, 0.5 * w, 0.0}, {1, 0, 0}, {0, 1, 0}, 0.5 * l, 0.5 * w));
  if (!bed.adiabatic_plate) walls.back().temperature = bed.plate_temperature;
  add(PlaneWall({0, 0, 0}, {1, 0, 0}));
  add(PlaneWall({0, 0, 0}, {0, 1, 0}));
  add(PlaneWall({0, w, 0}, {0, -1, 0}));
  const double edge = overflow_edge_height(layer_top, max_diameter);
  if (edge > 0.0) {
    add(RectangleWall({l, 0.5 * w, 0.5 * edge}, {0, 1, 0}, {0, 0, 1}, 0.5 * w, 0.5 * edge));
  }
  if (far == FarWall::gate) {
    const double beyond = edge > 0.0 ? 0.5 * max_diameter : 0.0;
    add(PlaneWall({l + beyond, 0, 0}, {-1, 0, 0}));
  }
  return walls;
}

std::vector<bool> on_the_overflow_rim(const Particles& particles, const BedSpec& bed,
                                      double layer_top, double max_diameter) {
  const double top = std::max(overflow_edge_height(layer_top, max_diameter), 0.0);
  std::vector<bool> on_rim(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3& x = particles.position[i];
    on_rim[i] = x.z > top && x.x + particles.radius[i] > bed.length;
  }
  return on_rim;
}

namespace {

/// How far a mesh blade's lower edge (the frontmost of its lowest points) lies behind its front,
/// in the blade's frame (MeshWallSpec): zero for a square edge, the radius for a rounded one.
double lower_edge_setback(const TriangleMesh& blade) {
  const double low = blade.bounds().lo.z;
  const double front = blade.bounds().hi.x;
  const double tolerance = 1e-6 * norm(blade.bounds().hi - blade.bounds().lo);
  double lowest_front = -std::numeric_limits<double>::infinity();
  for (const Vec3& p : blade.vertices()) {
    if (p.z <= low + tolerance) lowest_front = std::max(lowest_front, p.x);
  }
  return front - lowest_front;
}

}  // namespace

double recoat_sweep_time(const BedSpec& bed, double max_diameter, double blade_speed,
                         const TriangleMesh* blade_mesh) {
  const double setback = blade_mesh ? lower_edge_setback(*blade_mesh) : 0.0;
  return (bed.length + 3.0 * max_diameter + setback) / blade_speed;
}

std::vector<bool> inside_walls(const Particles& particles, const std::vector<Wall>& walls) {
  std::vector<bool> inside(particles.size(), false);
  for (const Wall& wall : walls) {
    visit_geometry(wall, [&](const auto& geometry) {
      WallTouches touches;
      for (std::size_t i = 0; i < particles.size(); ++i) {
        const double r = particles.radius[i];
        geometry.touch(particles.position[i], r, touches);
        for (int k = 0; k < touches.count; ++k) {
          if (touches.items[k].distance < r * (1.0 - 1e-9)) inside[i] = true;
        }
      }
    });
  }
  return inside;
}

std::vector<Wall> recoat_walls(const BedSpec& bed, double layer_top, double max_diameter,
                               double blade_speed, const TriangleMesh* blade_mesh) {
  const double d = max_diameter;
  std::vector<Wall> walls = bed_walls(bed, layer_top, d, FarWall::overflow_edge);
  WallGeometry shape =
      blade_mesh
          ? WallGeometry(blade_mesh->translated({0.0, 0.0, layer_top}))
          : WallGeometry(BoxWall({-2.0 * d, -bed.width, layer_top},
                                 {0.0, 2.0 * bed.width, layer_top + 1.0}, Containment::obstacle));
  Wall blade{.geometry = std::move(shape),
             .velocity = {blade_speed, 0.0, 0.0},
             .removal_time = recoat_sweep_time(bed, d, blade_speed, blade_mesh)};
  blade.material = bed.wall_material;
  walls.push_back(std::move(blade));
  return walls;
}

void add_fixed_mesh_walls(const ProcessSpec& spec, std::vector<Wall>& walls) {
  for (const MeshWallSpec& mesh : spec.mesh_walls) {
    if (mesh.motion != WallMotion::fixed) continue;
    walls.push_back(Wall{.geometry = mesh.mesh, .material = spec.bed.wall_material});
  }
}

const TriangleMesh* blade_mesh(const ProcessSpec& spec) {
  for (const MeshWallSpec& mesh : spec.mesh_walls) {
    if (mesh.motion == WallMotion::blade) return &mesh.mesh;
  }
  return nullptr;
}

Domain bed_domain(const BedSpec& bed, double max_diameter, FarWall far) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Domain d;
  d.low = {-max_diameter, -max_diameter, -max_diameter};
  const double beyond = far == FarWall::gate ? 2.0 * max_diameter : 0.0;
  d.high = {bed.length + beyond, bed.width + max_diameter, inf};
  return d;
}

}  // namespace dmls::engine
