#include "bed_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/laser/surface_depth.hpp"

namespace dmls::simulation {

namespace {

template <class Include>
TemperatureStatistics statistics(const engine::Particles& p, Include&& include) {
  TemperatureStatistics s;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!include(i)) continue;
    ++s.count;
    sum += p.temperature[i];
    s.min = std::min(s.min, p.temperature[i]);
    s.max = std::max(s.max, p.temperature[i]);
  }
  if (s.count == 0) return TemperatureStatistics{};
  s.mean = sum / static_cast<double>(s.count);
  double squares = 0.0;  // second pass: no cancellation of large squares
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (include(i)) squares += (p.temperature[i] - s.mean) * (p.temperature[i] - s.mean);
  }
  s.standard_deviation = std::sqrt(squares / static_cast<double>(s.count));
  return s;
}

}  // namespace

bool in_region(const engine::Vec3& x, const engine::ScanRectangle& r) {
  return r.covers(x.x, x.y);
}

TemperatureStatistics temperature_statistics(const engine::Particles& p) {
  return statistics(p, [](std::size_t) { return true; });
}

TemperatureStatistics temperature_statistics(const engine::Particles& p,
                                             const engine::ScanRectangle& region) {
  return statistics(p, [&](std::size_t i) { return in_region(p.position[i], region); });
}

bool in_hatched_strips(const engine::Vec3& x, const engine::ScanPath& path) {
  const double half = path.settings().hatch / 2;
  for (const engine::ScanSegment& s : path.segments()) {
    if (!s.beam_on) continue;
    const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
    const double length = std::hypot(dx, dy);
    if (!(length > 0.0)) continue;
    const double along = ((x.x - s.x0) * dx + (x.y - s.y0) * dy) / length;
    const double across = ((x.y - s.y0) * dx - (x.x - s.x0) * dy) / length;
    if (along >= 0.0 && along <= length && std::abs(across) <= half) return true;
  }
  return false;
}

std::vector<bool> surface_particles(const engine::Particles& p) {
  if (p.empty()) return {};
  double diameter = 0.0;
  for (const double r : p.radius) diameter += 2.0 * r;
  diameter /= static_cast<double>(p.size());
  const std::vector<double> depth = engine::depth_below_surface(p, diameter);
  std::vector<bool> mask(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) mask[i] = depth[i] <= 2.0 * p.radius[i];
  return mask;
}

TemperatureStatistics temperature_statistics(const engine::Particles& p,
                                             const engine::ScanRectangle& region,
                                             const std::vector<bool>& mask) {
  return statistics(p, [&](std::size_t i) { return mask[i] && in_region(p.position[i], region); });
}

double hatch_modulation(const engine::Particles& p, const engine::ScanRectangle& region,
                        double hatch_angle, double hatch, int bins) {
  const std::vector<bool> surface = surface_particles(p);
  const double sx = -std::sin(hatch_angle), sy = std::cos(hatch_angle);
  const auto across = [&](double x, double y) { return x * sx + y * sy; };
  double origin = std::numeric_limits<double>::infinity();
  for (const double x : {region.x_min, region.x_max}) {
    for (const double y : {region.y_min, region.y_max}) origin = std::min(origin, across(x, y));
  }
  std::vector<double> sum(static_cast<std::size_t>(bins), 0.0);
  std::vector<std::size_t> count(static_cast<std::size_t>(bins), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!surface[i] || !in_region(p.position[i], region)) continue;
    const double phase = std::fmod(across(p.position[i].x, p.position[i].y) - origin, hatch);
    const auto bin = std::min(static_cast<std::size_t>(phase / hatch * bins),
                              static_cast<std::size_t>(bins - 1));
    sum[bin] += p.temperature[i];
    ++count[bin];
  }
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t b = 0; b < sum.size(); ++b) {
    if (count[b] == 0) continue;
    low = std::min(low, sum[b] / static_cast<double>(count[b]));
    high = std::max(high, sum[b] / static_cast<double>(count[b]));
  }
  return high > low ? 0.5 * (high - low) : 0.0;
}

}  // namespace dmls::simulation
