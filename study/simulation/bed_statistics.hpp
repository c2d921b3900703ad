#pragma once
// Temperature statistics of a bed: over all particles and over the scanned region.
//
// The scanned region is the set of particles whose centre lies, seen from above, inside the scan
// rectangle; it is what "the bed under the laser" means in the responses and the time series.

#include "engine/laser/scan_path.hpp"
#include "engine/particles.hpp"

namespace dmls::simulation {

struct TemperatureStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
  double standard_deviation = 0.0;  ///< population standard deviation
};

TemperatureStatistics temperature_statistics(const engine::Particles& p);
TemperatureStatistics temperature_statistics(const engine::Particles& p,
                                             const engine::ScanRectangle& region);
bool in_region(const engine::Vec3& x, const engine::ScanRectangle& region);

}  // namespace dmls::simulation
