#include "simulation/bed_structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "engine/cell_grid.hpp"

namespace dmls::simulation {

namespace {

/// Volume of the sphere of radius r centred at height c that lies below the plane z = h.
double volume_below(double c, double r, double h) {
  const double t = std::clamp(h - c, -r, r);
  return std::numbers::pi * (r + t) * (r + t) * (2.0 * r - t) / 3.0;
}

/// The smallest of the ascending `sorted` that at least `share` of them do not exceed.
double percentile(const std::vector<double>& sorted, double share) {
  const auto rank = static_cast<std::size_t>(std::ceil(share * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

struct Interior {
  double x_min, x_max, y_min, y_max;
  bool holds(const engine::Vec3& x) const {
    return x.x >= x_min && x.x <= x_max && x.y >= y_min && x.y <= y_max;
  }
};

}  // namespace

std::optional<BedStructure> bed_structure(const engine::Particles& p, const engine::BedSpec& bed,
                                          double layer_top) {
  if (p.empty()) throw std::invalid_argument("bed structure: the bed holds no particle");
  BedStructure s;
  s.particles = p.size();
  std::vector<double> diameters(p.size());
  double largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    diameters[i] = 2.0 * p.radius[i];
    largest = std::max(largest, diameters[i]);
    s.mean_diameter += diameters[i];
  }
  const Interior interior{largest, bed.length - largest, largest, bed.width - largest};
  if (interior.x_max <= interior.x_min || interior.y_max <= interior.y_min) return std::nullopt;

  s.mean_diameter /= static_cast<double>(p.size());
  std::sort(diameters.begin(), diameters.end());
  s.d10 = percentile(diameters, 0.1);
  s.d50 = percentile(diameters, 0.5);
  s.d90 = percentile(diameters, 0.9);

  // Solid fraction of the layer's slab [0, layer_top] over the interior.
  double solid = 0.0;
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!interior.holds(p.position[i])) continue;
    inside.push_back(i);
    const double z = p.position[i].z, r = p.radius[i];
    solid += volume_below(z, r, layer_top) - volume_below(z, r, 0.0);
  }
  const double area = (interior.x_max - interior.x_min) * (interior.y_max - interior.y_min);
  s.solid_fraction = solid / (area * layer_top);
  if (inside.empty()) return s;

  // Contacts of each interior particle with any other.
  const engine::CellGrid grid(p.position, largest);
  std::size_t contacts = 0;
  for (const std::size_t i : inside) {
    grid.for_each_near(grid.cell_of(p.position[i]), [&](std::uint32_t j) {
      if (j == i) return;
      const double reach = p.radius[i] + p.radius[j];
      if (norm2(p.position[j] - p.position[i]) <= reach * reach) ++contacts;
    });
  }
  s.coordination_number = static_cast<double>(contacts) / static_cast<double>(inside.size());

  // The top surface: the highest particle top in each cell of one mean diameter.
  const double edge = s.mean_diameter;
  const auto cells = [edge](double extent) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(extent / edge - 1e-9)));
  };
  const std::size_t nx = cells(interior.x_max - interior.x_min);
  const std::size_t ny = cells(interior.y_max - interior.y_min);
  std::vector<double> top(nx * ny, -std::numeric_limits<double>::infinity());
  for (const std::size_t i : inside) {
    const auto cell = [edge](double offset, std::size_t n) {
      return std::min(n - 1, static_cast<std::size_t>(std::max(0.0, offset / edge)));
    };
    const std::size_t k = cell(p.position[i].y - interior.y_min, ny) * nx +
                          cell(p.position[i].x - interior.x_min, nx);
    top[k] = std::max(top[k], p.position[i].z + p.radius[i]);
  }
  std::vector<double> heights;
  for (const double h : top) {
    if (std::isfinite(h)) heights.push_back(h);
  }
  double sum = 0.0;
  for (const double h : heights) sum += h;
  s.mean_surface_height = sum / static_cast<double>(heights.size());
  double squares = 0.0;
  for (const double h : heights)
    squares += (h - s.mean_surface_height) * (h - s.mean_surface_height);
  s.surface_roughness = std::sqrt(squares / static_cast<double>(heights.size()));
  return s;
}

}  // namespace dmls::simulation
