#include "responses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dmls::campaign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const engine::LaserSpec* first_laser(const engine::ProcessSpec& spec) {
  for (const engine::StageSpec& s : spec.stages) {
    if (const auto* laser = std::get_if<engine::LaserSpec>(&s)) return laser;
  }
  return nullptr;
}

struct RegionHistory {
  double sintered = kNaN;
  double molten = kNaN;
  double time_above = kNaN;
  double in_window = kNaN;  ///< of the hatched surface: peak temperature in [T_s, liquidus)
};

/// Thermal history of the scanned region's particles at the end of the run.
RegionHistory region_history(const simulation::SimulationResult& r,
                             const engine::LaserSpec& laser) {
  const engine::Particles& p = r.particles;
  const engine::Material& m = r.spec.materials[static_cast<std::size_t>(r.spec.powder.material)];
  const double threshold = engine::sintering_threshold(m, r.spec.thermal.sintering_temperature);
  const std::vector<bool> surface = simulation::surface_particles(p);
  const engine::ScanPath path(laser.scan);  // the first layer's lines
  std::size_t count = 0, sintered = 0, molten = 0, on_surface = 0, in_window = 0;
  double time = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!simulation::in_region(p.position[i], laser.scan.area)) continue;
    ++count;
    sintered += p.peak_temperature[i] >= threshold ? 1 : 0;
    molten += (p.thermal_state[i] & engine::thermal_state::kMolten) ? 1 : 0;
    time += p.time_sintering[i];
    if (!surface[i] || !simulation::in_hatched_strips(p.position[i], path)) continue;
    ++on_surface;
    in_window += p.peak_temperature[i] >= threshold && p.peak_temperature[i] < m.liquidus ? 1 : 0;
  }
  if (count == 0) return {};
  const double n = static_cast<double>(count);
  return {
      static_cast<double>(sintered) / n, static_cast<double>(molten) / n, time / n,
      on_surface == 0 ? kNaN : static_cast<double>(in_window) / static_cast<double>(on_surface)};
}

}  // namespace

double energy_density(double power, double speed, double hatch, double layer) {
  return power / (speed * hatch * layer);
}

double build_rate(double speed, double hatch) {
  return speed * hatch;
}

std::vector<double> compute_responses(const simulation::SimulationResult& r) {
  double peak_mean = kNaN, peak = kNaN;
  for (const simulation::TimeSeriesRow& row : r.rows) {
    peak_mean = std::isnan(peak_mean) ? row.bed.mean : std::max(peak_mean, row.bed.mean);
  }
  for (const double t : r.particles.peak_temperature)
    peak = std::isnan(peak) ? t : std::max(peak, t);
  const engine::LaserSpec* laser = first_laser(r.spec);
  const bool lasered = laser != nullptr && r.after_laser.has_value();
  const RegionHistory history = laser ? region_history(r, *laser) : RegionHistory{};
  const double std_surface = lasered ? r.after_laser->surface.standard_deviation : kNaN;
  const double mean_surface = lasered ? r.after_laser->surface.mean : kNaN;
  return {peak_mean,
          r.rows.empty() ? kNaN : r.rows.back().bed.mean,
          peak,
          std_surface,
          std_surface / mean_surface,
          lasered ? r.after_laser->hatch_modulation : kNaN,
          history.sintered,
          history.molten,
          history.time_above,
          r.ledger.absorbed + r.ledger.imposed,
          laser ? energy_density(laser->power, laser->scan.speed, laser->scan.hatch,
                                 r.spec.bed.layer_thickness)
                : kNaN,
          laser ? build_rate(laser->scan.speed, laser->scan.hatch) : kNaN,
          r.wall_seconds,
          history.in_window};
}

}  // namespace dmls::campaign
