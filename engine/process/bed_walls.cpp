#include "bed_walls.hpp"

namespace dmls::engine {

std::vector<Wall> bed_walls(const BedSpec& bed, double layer_top, FarWall far,
                            double edge_clearance) {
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
  if (far == FarWall::gate) {
    add(PlaneWall({l, 0, 0}, {-1, 0, 0}));
  } else {
    const double edge = layer_top - edge_clearance;
    if (edge > 0.0) {
      add(RectangleWall({l, 0.5 * w, 0.5 * edge}, {0, 1, 0}, {0, 0, 1}, 0.5 * w, 0.5 * edge));
    }
  }
  return walls;
}

double recoat_sweep_time(const BedSpec& bed, double max_diameter, double blade_speed) {
  return (bed.length + 3.0 * max_diameter) / blade_speed;
}

std::vector<Wall> recoat_walls(const BedSpec& bed, double layer_top, double max_diameter,
                               double blade_speed) {
  const double d = max_diameter;
  std::vector<Wall> walls = bed_walls(bed, layer_top, FarWall::overflow_edge, d);
  Wall blade{.geometry = BoxWall({-2.0 * d, -bed.width, layer_top},
                                 {0.0, 2.0 * bed.width, layer_top + 1.0}, Containment::obstacle),
             .velocity = {blade_speed, 0.0, 0.0},
             .removal_time = recoat_sweep_time(bed, d, blade_speed)};
  blade.material = bed.wall_material;
  walls.push_back(std::move(blade));
  return walls;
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
