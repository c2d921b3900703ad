#include "campaign/execute/campaign_cost.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>
#include <variant>
#include <vector>

#include "campaign/store/campaign_store.hpp"
#include "engine/dem_system.hpp"
#include "engine/process/process_run.hpp"
#include "simulation/process_config.hpp"

namespace dmls::campaign {

namespace {

/// Steps the probe runs: enough to time the force loop over neighbour-list builds, few enough to
/// take about a second on the reference bed.
constexpr std::int64_t kProbeSteps = 600;

/// The steps of a bed's mechanics: the powder's fall from the insertion height (2.6 layers,
/// engine/process/mechanical_stages.cpp) and about 5 ms of the heap's settling, then the blade's
/// sweep over the bed and the 10 ms the bed needs after it to come to rest (the reference bed:
/// 9.7-10.6 ms, docs/process-model.md).
double mechanics_steps(const engine::ProcessSpec& s) {
  constexpr double kDepositSettling = 0.005;
  constexpr double kRecoatSettling = 0.010;
  const double fall = std::sqrt(2.0 * 2.6 * s.bed.layer_thickness / s.gravity);
  double sweep = 0.0;
  for (const engine::StageSpec& stage : s.stages) {
    if (const auto* recoat = std::get_if<engine::RecoatSpec>(&stage)) {
      sweep = s.bed.length / recoat->blade_speed + kRecoatSettling;
    }
  }
  return (fall + kDepositSettling + sweep) / s.mechanics_step;
}

/// The bed's poured particles, of its powder's mean volume, on a cubic lattice over the bed's
/// area with a spacing 2 % under the diameter: every particle touches six, about as many as in
/// a settled bed (a real pour's first steps are a free fall, several times cheaper per step
/// than the packed bed that follows, and would make the estimate too low).
engine::Particles touching_lattice(const engine::ProcessSpec& s, double count) {
  const double diameter = s.powder.sizes.value().mean_volume_diameter();
  const double spacing = 0.98 * diameter;
  const auto nx = std::max<long>(1, static_cast<long>(s.bed.length / spacing));
  const auto ny = std::max<long>(1, static_cast<long>(s.bed.width / spacing));
  const auto n = static_cast<long>(std::ceil(count));
  engine::Particles particles;
  engine::ParticleState p;
  p.radius = 0.5 * diameter;
  p.material = s.powder.material;
  p.density = s.materials.at(static_cast<std::size_t>(s.powder.material)).density;
  p.temperature = s.powder.initial_temperature;
  for (long k = 0; k < n; ++k) {
    p.position = {(0.5 + static_cast<double>(k % nx)) * spacing,
                  (0.5 + static_cast<double>((k / nx) % ny)) * spacing,
                  (0.5 + static_cast<double>(k / (nx * ny))) * spacing};
    particles.add(p);
  }
  return particles;
}

}  // namespace

BedCost probe_bed_cost(const config::Config& config, int threads) {
  const simulation::ProcessSetup setup = simulation::process_setup(config);
  BedCost cost;
  if (setup.initial_particles) return cost;  // the powder file is the bed
  const engine::ProcessSpec& s = setup.spec;
  cost.particles = simulation::poured_particles(s);
  engine::DemSettings settings;
  settings.time_step = s.mechanics_step;
  settings.gravity = {0.0, 0.0, 0.0};  // held together by nothing: the lattice barely moves
  settings.conduction = s.mechanics_conduction;
  settings.conductance = s.conductance;
  omp_set_num_threads(std::max(1, threads));
  const auto start = std::chrono::steady_clock::now();
  engine::DemSystem system(touching_lattice(s, cost.particles), s.materials, {}, settings);
  system.run(kProbeSteps);
  cost.probe_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cost.particle_steps_per_second = static_cast<double>(system.particles().size()) *
                                   static_cast<double>(kProbeSteps) /
                                   std::max(cost.probe_seconds, 1e-9);
  cost.steps = mechanics_steps(s);
  cost.seconds = cost.particles * cost.steps / cost.particle_steps_per_second;
  return cost;
}

StoredPoints stored_points(const std::filesystem::path& directory) {
  StoredPoints stored;
  std::vector<double> seconds;
  std::error_code missing;
  for (const auto& point : std::filesystem::directory_iterator(directory / "points", missing)) {
    std::ifstream in(point.path() / "result.json");
    if (!in) continue;
    const nlohmann::json record = nlohmann::json::parse(in, nullptr, false);
    if (record.is_discarded()) continue;  // not ours to judge here: the run will say
    try {
      const PointRecord r = record_from_json(record);
      if (r.ok) seconds.push_back(r.wall_seconds);  // a failed one runs again
    } catch (const nlohmann::json::exception&) {
      continue;  // a record of another version: the run will say
    }
  }
  stored.done = seconds.size();
  if (seconds.empty()) return stored;
  std::nth_element(seconds.begin(),
                   seconds.begin() + static_cast<std::ptrdiff_t>(seconds.size() / 2),
                   seconds.end());
  stored.median_seconds = seconds[seconds.size() / 2];
  return stored;
}

}  // namespace dmls::campaign
