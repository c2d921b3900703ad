#include "discharge_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "engine/dem_system.hpp"
#include "engine/insertion/insertion.hpp"

namespace dmls::validation {

namespace {

/// Least-squares slope of mass(t) over the departures between two mass fractions.
double steady_flow_rate(const std::vector<double>& times, std::size_t poured, double bead_mass,
                        const DischargeSetup& s) {
  const std::size_t begin = poured * s.steady_from_percent / 100;
  const std::size_t end = std::min(times.size(), poured * s.steady_to_percent / 100);
  if (end < begin + 10) throw std::runtime_error("too few beads left the container to measure");
  double st = 0, sm = 0, stt = 0, stm = 0;
  const double n = static_cast<double>(end - begin);
  for (std::size_t k = begin; k < end; ++k) {
    const double t = times[k];
    const double m = static_cast<double>(k + 1) * bead_mass;
    st += t;
    sm += m;
    stt += t * t;
    stm += t * m;
  }
  return (n * stm - st * sm) / (n * stt - st * st);
}

engine::Particles fill(const DischargeSetup& s) {
  engine::Particles beads;
  const engine::InsertionRequest request{
      {s.fill_low, s.fill_high},
      engine::ParticleCount{s.beads},
      {engine::SizeDistribution::mono(s.diameter), s.material.density, 0, {}, 300.0},
      s.seed,
      20000};
  engine::insert_particles(beads, request);
  return beads;
}

}  // namespace

DischargeResult run_discharge(const DischargeSetup& s) {
  std::vector<engine::Wall> walls = s.container;
  walls.push_back({engine::PlaneWall({0, 0, s.outlet_height}, {0, 0, 1}), {}, s.settle_time, 0});
  engine::DemSettings settings;
  settings.time_step = s.time_step;
  settings.skin = 0.2 * s.diameter;
  settings.domain.low.z = s.outlet_height - 2 * s.diameter;
  engine::DemSystem system(fill(s), {s.material}, std::move(walls), settings);
  DischargeResult result;
  const double bead_mass = system.particles().mass[0];
  result.total_mass = bead_mass * static_cast<double>(system.particles().size());
  system.run(static_cast<std::int64_t>(s.settle_time / s.time_step));

  std::vector<double> heights;
  for (const engine::Vec3& x : system.particles().position) heights.push_back(x.z);
  std::sort(heights.begin(), heights.end());
  result.fill_height = heights[heights.size() * 98 / 100] + 0.5 * s.diameter;
  const double steps_after = s.max_discharge_time / s.time_step;
  const std::size_t poured = system.particles().size();
  for (std::int64_t step = 0; step < static_cast<std::int64_t>(steps_after); ++step) {
    system.step();
    if (step % 1000 != 0) continue;
    if (system.departures().size() * 100 >= poured * s.stop_percent) break;
    const double last =
        system.departures().empty() ? s.settle_time : system.departures().back().time;
    if (system.time() - last > s.stall_time) break;
  }
  for (const engine::Departure& d : system.departures())
    result.times.push_back(d.time - s.settle_time);
  std::sort(result.times.begin(), result.times.end());
  result.flow_end = result.times.empty() ? 0.0 : result.times.back();
  result.discharged_mass = bead_mass * static_cast<double>(result.times.size());
  result.flow_rate = steady_flow_rate(result.times, poured, bead_mass, s);
  const std::size_t last = poured * 99 / 100;
  result.discharge_time = result.times.size() >= last ? result.times[last - 1]
                                                      : std::numeric_limits<double>::infinity();
  return result;
}

}  // namespace dmls::validation
