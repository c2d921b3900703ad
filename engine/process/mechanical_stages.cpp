// The mechanical stages of a ProcessRun: deposit (pour and settle) and recoat (blade sweep).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/insertion/insertion.hpp"
#include "engine/process/bed_walls.hpp"
#include "engine/process/process_run.hpp"

namespace dmls::engine {

namespace {

/// Random sequential addition reaches this solid fraction quickly; the pour region is sized
/// for it, so the powder falls about twice the layer's height.
constexpr double kPourSolidFraction = 0.25;
/// Initial downward speed of the poured powder: shortens the fall without hard impacts.
constexpr double kPourSpeed = 0.05;
/// Steps between checks of the settling criterion.
constexpr std::int64_t kCheckEvery = 200;

double rms_speed(const Particles& p) {
  if (p.empty()) return 0.0;
  double sum = 0.0;
  for (const Vec3& v : p.velocity) sum += norm2(v);
  return std::sqrt(sum / static_cast<double>(p.size()));
}

double highest_top(const Particles& p) {
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z + p.radius[i]);
  return top;
}

/// Whether heat would flow at all: not while every particle and a conducting plate share one
/// temperature.
bool isothermal(const Particles& p, const BedSpec& bed) {
  if (p.empty()) return true;
  const double common = bed.adiabatic_plate ? p.temperature.front() : bed.plate_temperature;
  return std::all_of(p.temperature.begin(), p.temperature.end(),
                     [&](double t) { return t == common; });
}

bool has_conductivity_table(const std::vector<Material>& materials) {
  return std::any_of(materials.begin(), materials.end(),
                     [](const Material& m) { return !m.conductivity_table.empty(); });
}

}  // namespace

DemSettings ProcessRun::mechanics_settings(FarWall far) const {
  DemSettings s;
  s.time_step = spec_.mechanics_step;
  s.gravity = {0.0, 0.0, -spec_.gravity};
  s.domain = bed_domain(spec_.bed, max_diameter(), far);
  s.conduction = spec_.mechanics_conduction && !has_conductivity_table(spec_.materials) &&
                 !isothermal(particles_, spec_.bed);
  s.conductance = spec_.conductance;
  s.contact = spec_.contact;
  s.sintering_temperature = spec_.thermal.sintering_temperature;
  return s;
}

void ProcessRun::take_mechanics_state(const DemSystem& system) {
  particles_ = system.particles();
  ledger_ = mechanics_opening_;
  ledger_ += system.heat_ledger();
}

std::string ProcessRun::conduction_note(const DemSystem& system) const {
  if (system.settings().conduction) return "; heat conducted with the mechanics";
  if (spec_.mechanics_conduction && has_conductivity_table(spec_.materials)) {
    return "; no conduction during mechanics (conductivity tables apply in thermal stages only)";
  }
  return "";
}

void ProcessRun::deposit(const DepositSpec& s, StageReport& report) {
  const BedSpec& bed = spec_.bed;
  const double base = highest_top(particles_);
  const double volume = poured_solid_volume(bed, s, layer_top() - base);
  // Centres keep a diameter's distance from the region's faces: size it on what they can reach.
  const double d = std::min(max_diameter(), 0.25 * std::min(bed.length, bed.width));
  const double height = volume / (kPourSolidFraction * (bed.length - d) * (bed.width - d)) + d;
  InsertionRequest request{
      {{0.0, 0.0, base}, {bed.length, bed.width, base + height}},
      TargetSolidVolume{volume},
      {spec_.powder.sizes.value(),
       spec_.materials[static_cast<std::size_t>(spec_.powder.material)].density,
       spec_.powder.material,
       {0.0, 0.0, -kPourSpeed},
       spec_.powder.initial_temperature},
      spec_.seed + static_cast<std::uint64_t>(position_.layer),
      20000};
  const std::size_t bed_below = particles_.size();
  const InsertionSummary poured = insert_particles(particles_, request);
  const DemSettings settings = mechanics_settings(FarWall::gate);
  mechanics_opening_ = ledger_;
  std::vector<Wall> walls = bed_walls(bed, layer_top(), max_diameter(), FarWall::gate);
  std::vector<Wall> fixtures;
  add_fixed_mesh_walls(spec_, fixtures);
  // The pour fills the bed's box; what it places inside a fixture is not poured (the bed below
  // rests against the fixtures, overlapping them as any contact does, and stays).
  std::vector<bool> keep = inside_walls(particles_, fixtures);
  keep.flip();
  std::fill(keep.begin(), keep.begin() + static_cast<std::ptrdiff_t>(bed_below), true);
  const auto not_poured = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), false));
  particles_.keep_only(keep);
  walls.insert(walls.end(), fixtures.begin(), fixtures.end());
  // Sampled before the particles move into the system: the stage's first row is the whole pour.
  begin_sampling(report.type, s.max_duration);
  DemSystem system(std::move(particles_), spec_.materials, std::move(walls), settings);
  if (governor_) system.set_governor(*governor_);
  const double fall = std::sqrt(2.0 * height / std::max(spec_.gravity, 1e-12));
  settle(system, s.settle_speed, fall, s.max_duration, report);
  report.note = fmt::format("poured {} particles{}; {}", poured.count - not_poured,
                            not_poured > 0 ? fmt::format(" ({} more fell inside the fixed walls "
                                                         "and were not poured)",
                                                         not_poured)
                                           : std::string(),
                            report.note);
  finish_mechanics(system, report);
}

void ProcessRun::recoat(const RecoatSpec& s, StageReport& report) {
  const BedSpec& bed = spec_.bed;
  const bool thin = bed.layer_thickness < max_diameter();
  const std::string thinner =
      fmt::format("the layer ({:.3g} um) is thinner than the largest particle ({:.3g} um)",
                  bed.layer_thickness * 1e6, max_diameter() * 1e6);
  if (thin) {
    observer_->note(fmt::format(
        "layer {} recoat: {}; the blade sweeps off every particle that stands above the layer's "
        "top",
        position_.layer, thinner));
  }
  const TriangleMesh* blade = blade_mesh(spec_);
  const double sweep = recoat_sweep_time(bed, max_diameter(), s.blade_speed, blade);
  std::vector<Wall> walls = recoat_walls(bed, layer_top(), max_diameter(), s.blade_speed, blade);
  add_fixed_mesh_walls(spec_, walls);
  const DemSettings settings = mechanics_settings(FarWall::overflow_edge);
  mechanics_opening_ = ledger_;
  begin_sampling(report.type, sweep + s.max_settle);  // before the particles move, as a deposit's
  DemSystem system(std::move(particles_), spec_.materials, std::move(walls), settings);
  if (governor_) system.set_governor(*governor_);
  advance_mechanics(system, sweep, report);
  settle(system, s.settle_speed, 0.0, s.max_settle, report);
  system.remove_particles(
      on_the_overflow_rim(system.particles(), bed, layer_top(), max_diameter()));
  finish_mechanics(system, report);
  // Nothing after an empty bed means anything (an empty bed would even look perfectly uniform).
  if (particles_.empty()) {
    throw SimulationError(
        fmt::format("layer {} recoat: the blade swept every particle off the bed{}",
                    position_.layer, thin ? " (" + thinner + ")" : ""));
  }
}

void ProcessRun::advance_mechanics(DemSystem& system, double duration, StageReport& report) {
  const double start = system.time();
  const double dt = system.settings().time_step;
  while (system.time() - start < duration) {
    const auto steps = std::min<std::int64_t>(
        kCheckEvery,
        std::max<std::int64_t>(
            1, static_cast<std::int64_t>(std::ceil((duration - (system.time() - start)) / dt))));
    system.run(steps);
    time_ += steps * dt;
    report.steps += steps;
    take_mechanics_state(system);
    observe(report.type);
  }
}

void ProcessRun::settle(DemSystem& system, double settle_speed, double min_time, double max_time,
                        StageReport& report) {
  const double start = system.time();
  const double dt = system.settings().time_step;
  for (;;) {
    const double elapsed = system.time() - start;
    const double speed = rms_speed(system.particles());
    if (elapsed >= min_time && speed < settle_speed) {
      report.note = fmt::format("settled: RMS speed {:.3g} m/s < {:.3g} m/s after {:.4g} s", speed,
                                settle_speed, elapsed);
      return;
    }
    if (elapsed >= max_time) {
      report.note = fmt::format("stopped at the time limit {:.4g} s with RMS speed {:.3g} m/s",
                                max_time, speed);
      observer_->note(
          fmt::format("layer {} {}: the powder did not settle below {:.3g} m/s within "
                      "{:.4g} s (RMS speed {:.3g} m/s)",
                      position_.layer, report.type, settle_speed, max_time, speed));
      return;
    }
    system.run(kCheckEvery);
    time_ += kCheckEvery * dt;
    report.steps += kCheckEvery;
    take_mechanics_state(system);
    observe(report.type);
  }
}

void ProcessRun::finish_mechanics(DemSystem& system, StageReport& report) {
  governor_ = system.governor();
  report.time_step = system.settings().time_step;
  report.removed = system.departures().size();
  report.contacts = system.contacts();
  report.note += conduction_note(system);
  take_mechanics_state(system);
  for (Vec3& v : particles_.velocity) v = {};
  for (Vec3& w : particles_.angular_velocity) w = {};
}

}  // namespace dmls::engine
