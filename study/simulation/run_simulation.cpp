#include "run_simulation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/particles.hpp"
#include "simulation/mechanics_progress.hpp"
#include "simulation/plausibility.hpp"

namespace dmls::simulation {

namespace {

engine::ScanRectangle scan_area(const engine::ProcessSpec& spec) {
  for (const engine::StageSpec& s : spec.stages) {
    if (const auto* laser = std::get_if<engine::LaserSpec>(&s)) return laser->scan.area;
  }
  return {0.0, spec.bed.length, 0.0, spec.bed.width};
}

/// Records the scanned region's statistics as each laser stage ends, and logs every stage.
class Observer : public SimulationOutput {
 public:
  Observer(const std::filesystem::path& directory, const engine::ProcessSpec& spec,
           const ProgressLine& progress)
      : SimulationOutput(directory, scan_area(spec)),
        spec_(spec),
        area_(scan_area(spec)),
        progress_(progress),
        mechanics_(spec, progress) {}

  void sample(const engine::ProcessState& s) override {
    SimulationOutput::sample(s);
    mechanics_.sample(s);
  }

  void stage_finished(const engine::ProcessState& s, const engine::StageReport& r) override {
    SimulationOutput::stage_finished(s, r);
    if (r.type == "laser") after_laser = laser_end(s);
    if (r.type == "recoat" && r.layer == 1) {
      after_recoat = bed_structure(s.particles, spec_.bed, spec_.bed.layer_thickness);
    }
    const TemperatureStatistics bed = temperature_statistics(s.particles);
    progress_(
        fmt::format("layer {} {:<7} t = {:.4g} s  {} steps of {:.3g} s  {} particles{}  {}"
                    "({:.1f} s)  {}",
                    r.layer, r.type, s.time, r.steps, r.time_step, r.particles,
                    r.removed ? fmt::format(" ({} removed)", r.removed) : std::string(),
                    bed.count ? fmt::format("mean T {:.1f} K  ", bed.mean) : std::string(),
                    r.wall_seconds, r.note));
  }
  void note(std::string_view text) override {
    SimulationOutput::note(text);
    progress_(fmt::format("warning: {}", text));
  }

  std::optional<LaserEnd> after_laser;
  std::optional<BedStructure> after_recoat;

 private:
  LaserEnd laser_end(const engine::ProcessState& s) const {
    const engine::LaserSpec& laser = std::get<engine::LaserSpec>(
        s.position.stage < spec_.stages.size() ? spec_.stages[s.position.stage] : spec_.stages[0]);
    const double angle = laser.hatch_angle_of_layer(s.position.layer);
    return {temperature_statistics(s.particles, area_),
            temperature_statistics(s.particles, area_, surface_particles(s.particles)),
            hatch_modulation(s.particles, area_, angle, laser.scan.hatch), s.time};
  }

  const engine::ProcessSpec& spec_;
  engine::ScanRectangle area_;
  const ProgressLine& progress_;
  MechanicsProgress mechanics_;
};

engine::ProcessRun start_run(ProcessSetup& setup, engine::ProcessObserver& observer,
                             std::optional<BedStart>& bed) {
  if (bed) {
    return engine::ProcessRun::resume(setup.spec, observer, std::move(bed->particles),
                                      bed->position);
  }
  if (setup.initial_particles) {
    return engine::ProcessRun::resume(setup.spec, observer, std::move(*setup.initial_particles),
                                      setup.start);
  }
  return engine::ProcessRun(setup.spec, observer);
}

}  // namespace

SimulationResult run_simulation(const config::Config& config,
                                const std::filesystem::path& directory,
                                const ProgressLine& progress, std::optional<BedStart> bed,
                                const StageStarting& starting) {
  const auto start = std::chrono::steady_clock::now();
  ProcessSetup setup = process_setup(config);
  progress(setup.time_step.message);
  std::vector<std::string> implausible;
  for (const config::Diagnostic& w : plausibility_warnings(config, setup.spec)) {
    implausible.push_back(w.located());
    progress(w.format("warning"));
  }
  std::filesystem::create_directories(directory);
  Observer observer(directory, setup.spec, progress);
  engine::ProcessRun run = start_run(setup, observer, bed);
  while (!run.finished()) {
    if (starting)
      starting(fmt::format("{}, layer {}", run.next_stage_type(), run.position().layer));
    run.run_stage();
  }
  observer.finish();
  SimulationResult result;
  result.spec = setup.spec;
  result.rows = observer.rows();
  result.stages = run.reports();
  result.particles = run.particles();
  result.ledger = run.ledger();
  result.beam_missed = run.beam_missed();
  result.warnings = implausible;
  for (const std::string& note : observer.notes()) result.warnings.push_back(note);
  result.after_laser = observer.after_laser;
  result.after_recoat = observer.after_recoat;
  if (setup.time_step.verdict != engine::TimeStepCheck::Verdict::fine) {
    result.warnings.push_back(setup.time_step.message);
  }
  std::size_t boiled = 0;
  for (const std::uint8_t s : result.particles.thermal_state) {
    boiled += (s & engine::thermal_state::kBoiled) ? 1 : 0;
  }
  if (boiled > 0) {
    result.warnings.push_back(fmt::format(
        "{} particles exceeded the boiling point: evaporation, which the model does not "
        "include, would have removed heat there, so their temperatures are not physical",
        boiled));
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_summary(directory / "summary.json", result, config.source_file());
  return result;
}

BedStart make_bed(const config::Config& config, const std::filesystem::path& directory,
                  const ProgressLine& progress) {
  ProcessSetup setup = process_setup(config);
  progress(setup.time_step.message);
  std::filesystem::create_directories(directory);
  Observer observer(directory, setup.spec, progress);
  std::optional<BedStart> none;
  engine::ProcessRun run = start_run(setup, observer, none);
  while (!run.finished() && run.position().layer == 1 &&
         (run.next_stage_type() == "deposit" || run.next_stage_type() == "recoat")) {
    run.run_stage();
  }
  observer.finish();
  return {run.particles(), run.position()};
}

namespace {

nlohmann::json stage_json(const engine::StageReport& r) {
  return {{"type", r.type},
          {"layer", r.layer},
          {"start_time", r.start_time},
          {"end_time", r.end_time},
          {"steps", r.steps},
          {"time_step", r.time_step},
          {"particles", r.particles},
          {"removed", r.removed},
          {"contacts", r.contacts},
          {"wall_seconds", r.wall_seconds},
          {"note", r.note}};
}

nlohmann::json statistics_json(const TemperatureStatistics& s) {
  return {{"count", s.count},
          {"mean", s.mean},
          {"min", s.min},
          {"max", s.max},
          {"std", s.standard_deviation}};
}

}  // namespace

void write_summary(const std::filesystem::path& file, const SimulationResult& r,
                   const std::string& input_file) {
  double peak_mean = 0.0;
  for (const TimeSeriesRow& row : r.rows) peak_mean = std::max(peak_mean, row.bed.mean);
  double peak = 0.0;
  std::size_t sintered = 0, molten = 0, boiled = 0;
  for (std::size_t i = 0; i < r.particles.size(); ++i) {
    peak = std::max(peak, r.particles.peak_temperature[i]);
    const std::uint8_t s = r.particles.thermal_state[i];
    sintered += (s & engine::thermal_state::kSintered) ? 1 : 0;
    molten += (s & engine::thermal_state::kMolten) ? 1 : 0;
    boiled += (s & engine::thermal_state::kBoiled) ? 1 : 0;
  }
  const engine::HeatLedger& l = r.ledger;
  const double input = l.absorbed + l.imposed;
  nlohmann::json j = {
      {"input", input_file},
      {"peak_mean_temperature", peak_mean},
      {"final_mean_temperature", r.rows.empty() ? 0.0 : r.rows.back().bed.mean},
      {"peak_particle_temperature", peak},
      {"energy",
       {{"absorbed", l.absorbed},
        {"imposed", l.imposed},
        {"stored", l.stored},
        {"lost_to_walls", l.lost_to_walls},
        {"radiated", l.radiated},
        {"beam_missed", r.beam_missed},
        {"imbalance", l.imbalance()},
        {"relative_imbalance", input > 0.0 ? l.imbalance() / input : 0.0}}},
      {"particles",
       {{"count", r.particles.size()},
        {"sintered", sintered},
        {"molten", molten},
        {"boiled", boiled}}},
      {"bed",
       {{"length", r.spec.bed.length},
        {"width", r.spec.bed.width},
        {"wall_height", r.spec.bed.wall_height},
        {"layer_thickness", r.spec.bed.layer_thickness}}},
      {"stages", nlohmann::json::array()},
      {"warnings", r.warnings},
      {"wall_seconds", r.wall_seconds},
  };
  if (r.after_laser) {
    j["after_laser"] = {{"time", r.after_laser->time},
                        {"scanned_region", statistics_json(r.after_laser->scanned)},
                        {"scanned_surface", statistics_json(r.after_laser->surface)},
                        {"hatch_modulation", r.after_laser->hatch_modulation}};
  }
  if (r.after_recoat) {
    const BedStructure& b = *r.after_recoat;
    j["bed_after_recoat"] = {{"particles", b.particles},
                             {"solid_fraction", b.solid_fraction},
                             {"coordination_number", b.coordination_number},
                             {"surface_roughness", b.surface_roughness},
                             {"mean_surface_height", b.mean_surface_height},
                             {"mean_diameter", b.mean_diameter},
                             {"d10", b.d10},
                             {"d50", b.d50},
                             {"d90", b.d90}};
  }
  for (const engine::StageSpec& stage : r.spec.stages) {
    if (const auto* laser = std::get_if<engine::LaserSpec>(&stage)) {
      const engine::ScanRectangle& a = laser->scan.area;  // what the reports draw and average
      j["scan_area"] = {
          {"x_min", a.x_min}, {"x_max", a.x_max}, {"y_min", a.y_min}, {"y_max", a.y_max}};
      break;
    }
  }
  for (const engine::StageReport& s : r.stages) j["stages"].push_back(stage_json(s));
  std::ofstream out(file);
  out << j.dump(2) << '\n';
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write the file", file.string()));
}

}  // namespace dmls::simulation
