// The reference process, its bed and laser runs from it, shared by the process validation cases.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "simulation/bed_statistics.hpp"
#include "validation/process_cases.hpp"

namespace dmls::validation {

namespace {

/// Collects the mean bed temperature and the scanned region at the end of laser stages.
class Recorder : public engine::ProcessObserver {
 public:
  explicit Recorder(const engine::LaserSpec& laser) : laser_(laser) {}
  void sample(const engine::ProcessState& s) override {
    run.time.push_back(s.time);
    run.mean_temperature.push_back(simulation::temperature_statistics(s.particles).mean);
  }
  void stage_finished(const engine::ProcessState& s, const engine::StageReport& r) override {
    if (r.type != "laser") return;
    const engine::ScanRectangle& area = laser_.scan.area;
    const auto scanned = simulation::temperature_statistics(
        s.particles, area, simulation::surface_particles(s.particles));
    run.scanned_mean = scanned.mean;
    run.scanned_std = scanned.standard_deviation;
    run.hatch_modulation =
        simulation::hatch_modulation(s.particles, area, laser_.scan.hatch_angle, laser_.scan.hatch);
  }
  LaserRun run;

 private:
  engine::LaserSpec laser_;
};

const engine::LaserSpec& laser_of(const engine::ProcessSpec& spec) {
  for (const auto& stage : spec.stages) {
    if (const auto* laser = std::get_if<engine::LaserSpec>(&stage)) return *laser;
  }
  throw std::invalid_argument("the process has no laser stage");
}

}  // namespace

engine::ProcessSpec reference_process(Size size) {
  const bool full = size == Size::full;
  engine::ProcessSpec spec;
  engine::Material& steel = spec.materials[0];  // 15-5 PH, as the reference model: no melting
  steel.mechanics_youngs_modulus = 5e6;
  steel.latent_heat = 0.0;
  steel.solidus = 1677.15;
  steel.liquidus = 1713.15;
  // Reduced size: the same bed and beam with 60 um powder in a 0.15 mm layer, an eighth of the
  // particles, and a time step twice as long (the Rayleigh time scales with the radius).
  const double diameter = full ? 30e-6 : 60e-6;
  spec.powder.sizes = engine::SizeDistribution::mono(diameter);
  spec.bed.layer_thickness = full ? 0.2e-3 : 0.15e-3;
  spec.mechanics_step = 4.86e-7 * diameter / 30e-6;  // 15 % of the Rayleigh time at 5 MPa
  engine::LaserSpec laser;
  const double margin = 0.15e-3;
  laser.scan.area = {margin, spec.bed.length - margin, margin, spec.bed.width - margin};
  laser.spot_diameter = 300e-6;
  laser.scan.hatch = 0.1e-3;
  laser.scan.speed = 0.8;
  // The reference cycle of the input (its `[[stage]]` defaults): settle to 1 mm/s within 50 ms,
  // a blade at 100 mm/s, a hold of 1 ms.
  spec.stages = {engine::DepositSpec{.settle_speed = 1e-3, .max_duration = 0.05},
                 engine::RecoatSpec{.blade_speed = 0.1}, laser, engine::HoldSpec{.duration = 1e-3}};
  return spec;
}

ReadyBed make_bed(const engine::ProcessSpec& spec) {
  engine::ProcessObserver quiet;
  engine::ProcessRun run(spec, quiet);
  while (run.next_stage_type() == "deposit" || run.next_stage_type() == "recoat") run.run_stage();
  return {run.particles(), run.position()};
}

LaserRun run_laser(const engine::ProcessSpec& spec, const ReadyBed& bed) {
  Recorder recorder(laser_of(spec));
  engine::ProcessRun run = engine::ProcessRun::resume(spec, recorder, bed.particles, bed.position);
  run.run_all();
  LaserRun result = recorder.run;
  result.peak_mean =
      *std::max_element(result.mean_temperature.begin(), result.mean_temperature.end());
  result.final_mean = result.mean_temperature.back();
  result.ledger = run.ledger();
  result.beam_missed = run.beam_missed();
  return result;
}

}  // namespace dmls::validation
