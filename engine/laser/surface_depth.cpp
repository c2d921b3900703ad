#include "surface_depth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dmls::engine {

std::vector<double> depth_below_surface(const Particles& p, double column) {
  if (!(column > 0.0) || !std::isfinite(column)) {
    throw std::invalid_argument("depth_below_surface: the column size must be positive");
  }
  if (p.empty()) return {};
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  for (const Vec3& c : p.position) {
    x0 = std::min(x0, c.x);
    y0 = std::min(y0, c.y);
    x1 = std::max(x1, c.x);
    y1 = std::max(y1, c.y);
  }
  const auto nx = static_cast<std::int64_t>((x1 - x0) / column) + 1;
  const auto ny = static_cast<std::int64_t>((y1 - y0) / column) + 1;
  const auto cell = [&](const Vec3& c) {
    return std::pair{static_cast<std::int64_t>((c.x - x0) / column),
                     static_cast<std::int64_t>((c.y - y0) / column)};
  };
  std::vector<double> top(static_cast<std::size_t>(nx * ny),
                          -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto [a, b] = cell(p.position[i]);
    double& t = top[static_cast<std::size_t>(b * nx + a)];
    t = std::max(t, p.position[i].z + p.radius[i]);
  }
  std::vector<double> depth(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto [a, b] = cell(p.position[i]);
    double surface = -std::numeric_limits<double>::infinity();
    for (std::int64_t v = std::max<std::int64_t>(b - 1, 0); v <= std::min(b + 1, ny - 1); ++v) {
      for (std::int64_t u = std::max<std::int64_t>(a - 1, 0); u <= std::min(a + 1, nx - 1); ++u) {
        surface = std::max(surface, top[static_cast<std::size_t>(v * nx + u)]);
      }
    }
    depth[i] = surface - p.position[i].z;
  }
  return depth;
}

}  // namespace dmls::engine
