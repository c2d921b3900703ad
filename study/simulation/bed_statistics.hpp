#pragma once
// Temperature statistics of a bed: over all particles and over the scanned region.
//
// The scanned region is the set of particles whose centre lies, seen from above, inside the scan
// rectangle; it is what "the bed under the laser" means in the responses and the time series.
// Its surface is the part of it the beam sees and the next layer is built on: the particles whose
// centre lies within one of their diameters of the local top of the bed (surface_depth.hpp).
// Uniformity is judged there — below it the bed is cold whatever the hatch — as in the reference
// model's top views.

#include <vector>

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
/// Whether `x`, seen from above, lies in the hatch-wide strip of one of the beam-on lines of
/// `path`: within half a hatch of the line across it and between its ends along it. The strips
/// are what the scan covers; the scan rectangle is wider by what is left when as many whole
/// strips as fit are placed (ScanPath's rule), a part no line heats, whose share of the rectangle
/// jumps with the number of lines.
bool in_hatched_strips(const engine::Vec3& x, const engine::ScanPath& path);
/// Which particles form the top surface of the bed.
std::vector<bool> surface_particles(const engine::Particles& p);
/// Statistics of the particles of `region` for which `mask` is true.
TemperatureStatistics temperature_statistics(const engine::Particles& p,
                                             const engine::ScanRectangle& region,
                                             const std::vector<bool>& mask);

/// The hatch non-uniformity index: half the peak-to-peak range of the mean temperature of the
/// region's surface particles binned by their phase across the scan lines (the coordinate across
/// the lines at `hatch_angle`, modulo `hatch`, in `bins` bins), K. Zero for a field that does not
/// vary from line to line; large when hot tracks alternate with cold gaps.
double hatch_modulation(const engine::Particles& p, const engine::ScanRectangle& region,
                        double hatch_angle, double hatch, int bins = 8);

}  // namespace dmls::simulation
