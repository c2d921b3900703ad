#include "bed_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  return x.x >= r.x_min && x.x <= r.x_max && x.y >= r.y_min && x.y <= r.y_max;
}

TemperatureStatistics temperature_statistics(const engine::Particles& p) {
  return statistics(p, [](std::size_t) { return true; });
}

TemperatureStatistics temperature_statistics(const engine::Particles& p,
                                             const engine::ScanRectangle& region) {
  return statistics(p, [&](std::size_t i) { return in_region(p.position[i], region); });
}

}  // namespace dmls::simulation
