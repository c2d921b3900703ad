#include "process_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "config/input_file.hpp"
#include "config/schema.hpp"
#include "config/smallest_particle.hpp"
#include "config/units.hpp"
#include "engine/contact_time_scales.hpp"
#include "engine/io/particle_checks.hpp"
#include "engine/io/particle_csv.hpp"
#include "engine/thermal/gas.hpp"
#include "engine/walls/stl_reader.hpp"
#include "simulation/input_material.hpp"
#include "simulation/plausibility.hpp"

namespace dmls::simulation {

namespace {

using config::Config;

/// Fraction of the Rayleigh time used when time.step is not given.
constexpr double kRayleighFraction = 0.15;

engine::Truncation truncation(const Config& c) {
  engine::Truncation t;
  if (auto low = c.optional_real("powder.diameter_min")) t.min = *low;
  if (auto high = c.optional_real("powder.diameter_max")) t.max = *high;
  return t;
}

engine::SizeDistribution distribution_of(const Config& c) {
  const std::string& kind = c.text("powder.distribution");
  const double d = c.real("powder.diameter");
  if (kind == "normal")
    return engine::SizeDistribution::normal(d, c.real("powder.diameter_sd"), truncation(c));
  if (kind == "lognormal") {
    return engine::SizeDistribution::lognormal(d, c.real("powder.log_sd"), truncation(c));
  }
  if (kind == "table") {
    return engine::SizeDistribution::table(c.real_list("powder.table_diameters"),
                                           c.real_list("powder.table_mass_fractions"));
  }
  if (kind == "mono") return engine::SizeDistribution::mono(d);
  throw std::logic_error(fmt::format("powder.distribution = \"{}\" has no meaning here", kind));
}

engine::SizeDistribution sizes(const Config& c) {
  try {
    return distribution_of(c);
  } catch (const std::invalid_argument& refused) {
    // The engine's own check of the distribution, for what the schema and the consistency
    // rules cannot see: a located refusal, never an escaped exception.
    config::reject_at(c, "powder.distribution", refused.what());
  }
}

}  // namespace

double scan_margin(const Config& c) {
  return c.real("laser.margin");
}

std::optional<std::filesystem::path> powder_file(const Config& c) {
  // The loader resolved it against the input's folder.
  if (const auto file = c.optional_text("powder.file")) return *file;
  return std::nullopt;
}

engine::LaserSpec laser_spec(const Config& c) {
  engine::LaserSpec s;
  s.source = engine::choice_of(engine::kSourceKinds, c.text("laser.source"));
  s.power = c.real("laser.power");
  s.absorptivity = c.real("laser.absorptivity");
  s.spot_diameter = c.real("laser.spot_diameter");
  if (auto inner = c.optional_real("laser.ring_inner_diameter")) s.ring_inner_diameter = *inner;
  const double margin = scan_margin(c);
  // The shift moves the whole scan rectangle (a campaign's replicates draw it: where on its bed
  // a replicate's scan lies is a nuisance of the experiment, docs/campaigns.md).
  const double dx = c.real("laser.shift_x");
  const double dy = c.real("laser.shift_y");
  s.scan.area = {margin + dx, c.real("bed.length") - margin + dx, margin + dy,
                 c.real("bed.width") - margin + dy};
  s.scan.hatch = c.real("laser.hatch");
  s.scan.speed = c.real("laser.speed");
  s.scan.jump_speed = c.real("laser.jump_speed");
  s.scan.pattern = engine::choice_of(engine::kScanPatterns, c.text("laser.pattern"));
  s.scan.corner = engine::choice_of(engine::kStartCorners, c.text("laser.start_corner"));
  s.scan.hatch_angle = c.real("laser.hatch_angle");
  s.layer_rotation = c.real("laser.layer_rotation");
  if (auto cap = c.optional_real("laser.max_temperature")) s.max_temperature = *cap;
  if (auto depth = c.optional_real("laser.rosenthal_depth")) s.depth = *depth;
  s.keep_maximum = c.text("laser.rosenthal_update") == "maximum";
  return s;
}

engine::BedSpec bed_spec(const Config& c) {
  return {c.real("bed.length"),
          c.real("bed.width"),
          c.real("bed.height"),
          c.real("bed.layer_thickness"),
          c.real("bed.plate_temperature"),
          0,
          c.flag("bed.adiabatic_plate")};
}

int layer_count(const Config& c) {
  return static_cast<int>(c.integer("bed.layers"));
}

namespace {

/// The powder's temperature when poured (bed.initial_temperature).
double initial_temperature(const Config& c) {
  return c.real("bed.initial_temperature");
}

/// Whether deposit and recoat conduct heat (thermal.mechanics_conduction).
bool mechanics_conduction(const Config& c) {
  return c.flag("thermal.mechanics_conduction");
}

/// A stage of `type` whose settings `real(leaf)` and `text(leaf)` give.
template <class Real, class Text>
engine::StageSpec stage_of_type(const Config& c, const std::string& type, Real&& real,
                                Text&& text) {
  if (type == "deposit") {
    return engine::DepositSpec{.settle_speed = real("settle_speed"),
                               .max_duration = real("max_duration")};
  }
  if (type == "recoat") {
    return engine::RecoatSpec{.blade_speed = real("blade_speed"),
                              .settle_speed = real("rest_speed"),
                              .max_settle = real("max_settle")};
  }
  if (type == "hold") return engine::HoldSpec{.duration = real("duration")};
  if (type == "cool") {
    return engine::CoolSpec{
        .end_temperature = real("end_temperature"),
        .max_duration = real("max_duration"),
        .measure = engine::choice_of(engine::kCoolMeasures, text("cool_measure"))};
  }
  if (type == "laser") return laser_spec(c);
  throw std::logic_error(fmt::format("stage.type = \"{}\" has no stage here", type));
}

std::vector<engine::StageSpec> stages(const Config& c) {
  std::vector<engine::StageSpec> list;
  for (std::size_t i = 1; i <= c.entries("stage"); ++i) {
    list.push_back(stage_of_type(
        c, c.text(config::entry_key("stage", i, "type")),
        [&](const char* leaf) { return c.real(config::entry_key("stage", i, leaf)); },
        [&](const char* leaf) { return c.text(config::entry_key("stage", i, leaf)); }));
  }
  if (!list.empty()) return list;
  // The reference cycle, each stage with the schema's defaults of the [[stage]] keys.
  for (const char* type : {"deposit", "recoat", "laser", "hold"}) {
    const auto fallback = [&c](const char* leaf) {
      return *c.schema().find_key(std::string("stage.") + leaf)->default_value;
    };
    list.push_back(stage_of_type(
        c, type, [&](const char* leaf) { return std::get<double>(fallback(leaf)); },
        [&](const char* leaf) { return std::get<std::string>(fallback(leaf)); }));
  }
  return list;
}

engine::ContactModelChoice contact(const Config& c) {
  engine::ContactModelChoice choice;
  choice.normal = engine::choice_of(engine::kNormalModels, c.text("contact.normal"));
  choice.damping = engine::choice_of(engine::kDampingModels, c.text("contact.damping"));
  choice.tangential = engine::choice_of(engine::kTangentialModels, c.text("contact.tangential"));
  choice.rolling = engine::choice_of(engine::kRollingModels, c.text("contact.rolling"));
  choice.impact_speed = c.real("contact.impact_speed");
  return choice;
}

engine::TimeStepCheck mechanics_step(const Config& c, engine::ProcessSpec& spec) {
  // A powder from a file has no size keys: the step is chosen for powder.diameter.
  const std::optional<config::SmallestParticle> smallest = config::smallest_particle(c);
  const double radius = 0.5 * (smallest ? smallest->typical : c.real("powder.diameter"));
  const double chosen =
      c.optional_real("time.step")
          .value_or(
              kRayleighFraction *
              engine::check_time_step(1.0, spec.materials, radius, spec.contact).rayleigh_time);
  spec.mechanics_step = chosen;
  engine::TimeStepCheck check =
      engine::check_time_step(chosen, spec.materials, radius, spec.contact);
  if (check.verdict == engine::TimeStepCheck::Verdict::refuse && !c.flag("time.force_step")) {
    config::reject_at(c, "time.step",
                      check.message + " (set time.force_step = true to run anyway)");
  }
  return check;
}

void thermal(const Config& c, engine::ProcessSpec& spec) {
  spec.conductance.model =
      engine::choice_of(engine::kConductanceModels, c.text("thermal.conduction"));
  spec.conductance.area_correction = c.flag("thermal.area_correction");
  spec.mechanics_conduction = mechanics_conduction(c);
  const std::vector<std::string>& paths = c.word_list("thermal.paths");
  const auto chosen = [&](std::string_view name) {
    return std::find(paths.begin(), paths.end(), name) != paths.end();
  };
  spec.thermal.paths.contact = chosen("contact");
  spec.thermal.paths.radiation = chosen("radiation");
  spec.thermal.paths.lens = c.real("thermal.lens");
  if (chosen("gas") && c.text("atmosphere.gas") != "vacuum") {
    const engine::Gas& gas = engine::gas_preset(c.text("atmosphere.gas"));
    spec.thermal.paths.gas = engine::GasGapSettings{
        .gas = gas,
        .pressure = c.real("atmosphere.pressure"),
        .accommodation =
            c.optional_real("atmosphere.accommodation").value_or(gas.steel_accommodation)};
  }
  spec.thermal.ambient_temperature = c.real("thermal.ambient_temperature");
  if (auto t = c.optional_real("thermal.sintering_temperature")) {
    spec.thermal.sintering_temperature = *t;
  }
  spec.thermal_step = c.optional_real("time.thermal_step");
  spec.thermal_safety = c.real("time.thermal_safety");
}

/// A given bed must lie inside the bed walls and be free of overlaps deeper than a settled
/// bed's contacts (5 % of the radius); otherwise the first step would release the stored
/// elastic energy as an explosion.
void check_given_particles(const Config& c, const engine::Particles& p,
                           const engine::BedSpec& bed) {
  if (p.empty()) config::reject_at(c, "powder.file", "the file holds no particles");
  const double r_min = *std::min_element(p.radius.begin(), p.radius.end());
  const auto overlaps = engine::find_overlaps(p, 0.05 * r_min);
  if (!overlaps.empty()) {
    const auto& o = overlaps.front();
    config::reject_at(
        c, "powder.file",
        fmt::format("{} pairs of particles overlap by more than 5 % of a radius; the first are "
                    "ids {} and {} (overlap {})",
                    overlaps.size(), p.id[o.first], p.id[o.second],
                    config::quantity_text(o.depth, "", "m", 3)));
  }
  const double slack = 0.05 * r_min;
  const engine::Box inside{{-slack, -slack, -slack},
                           {bed.length + slack, bed.width + slack, bed.wall_height + slack}};
  const auto outside = engine::find_outside(p, inside);
  if (!outside.empty()) {
    const engine::Vec3& x = p.position[outside.front()];
    config::reject_at(
        c, "powder.file",
        // In the unit of the bed's length, the particles' positions too.
        fmt::format("{} particles lie outside the bed (0..{}, 0..{}, 0..{}); the first is id {} "
                    "at ({}, {}, {})",
                    outside.size(), c.shown("bed.length", bed.length),
                    c.shown("bed.width", bed.width), c.shown("bed.height", bed.wall_height),
                    p.id[outside.front()], c.shown("bed.length", x.x), c.shown("bed.length", x.y),
                    c.shown("bed.length", x.z)));
  }
}

/// Where a key of the file is, for a refusal of what its value names (a file's content).
config::Location where_of(const Config& c, const std::string& key) {
  const config::Setting* setting = c.find(key);
  return setting->origin == config::Origin::file ? setting->where
                                                 : config::Location{c.source_file(), 0, 0};
}

/// The [[wall]] meshes, each read from its STL file and checked as the process will use it.
std::vector<engine::MeshWallSpec> mesh_walls(const Config& c, const engine::ProcessSpec& spec) {
  std::vector<engine::MeshWallSpec> walls;
  for (std::size_t i = 1; i <= c.entries("wall"); ++i) {
    const std::string file = config::entry_key("wall", i, "file");
    const std::filesystem::path path = c.text(file);  // resolved against the input's folder
    config::check_bounded(path, config::kMaximumDataBytes, where_of(c, file), file);
    const auto motion = c.text(config::entry_key("wall", i, "motion")) == "blade"
                            ? engine::WallMotion::blade
                            : engine::WallMotion::fixed;
    try {
      walls.push_back(
          {engine::read_stl(path, c.real(config::entry_key("wall", i, "length_unit"))), motion});
      engine::ProcessSpec with = spec;  // refused at the line of the wall that breaks a rule
      with.mesh_walls = walls;
      engine::check_mesh_walls(with);
    } catch (const std::exception& e) {
      config::reject_at(c, file, e.what());
    }
  }
  return walls;
}

}  // namespace

bool making_the_bed_conducts_heat(const Config& c) {
  if (!mechanics_conduction(c)) return false;
  if (powder_file(c)) return true;
  const engine::BedSpec bed = bed_spec(c);
  return !bed.adiabatic_plate && bed.plate_temperature != initial_temperature(c);
}

bool is_thermal_stage(const engine::StageSpec& stage) {
  return std::holds_alternative<engine::LaserSpec>(stage) ||
         std::holds_alternative<engine::HoldSpec>(stage) ||
         std::holds_alternative<engine::CoolSpec>(stage);
}

std::size_t first_thermal_stage(const engine::ProcessSpec& spec) {
  for (std::size_t i = 0; i < spec.stages.size(); ++i) {
    if (is_thermal_stage(spec.stages[i])) return i;
  }
  return spec.stages.size();
}

double poured_particles(const engine::ProcessSpec& spec) {
  // The first layer's pour onto the plate (a stage list without a deposit pours nothing itself
  // but is sized as if it did: the plausibility limits apply to a bed of that size).
  engine::DepositSpec deposit;
  for (const engine::StageSpec& stage : spec.stages) {
    if (const auto* d = std::get_if<engine::DepositSpec>(&stage)) {
      deposit = *d;
      break;
    }
  }
  return engine::poured_solid_volume(spec.bed, deposit, spec.bed.layer_thickness) /
         spec.powder.sizes.value().mean_volume();
}

ProcessSetup process_setup(const Config& c) {
  ProcessSetup setup;
  engine::ProcessSpec& spec = setup.spec;
  spec.materials = {input_material(c)};
  spec.contact = contact(c);
  spec.bed = bed_spec(c);
  spec.powder = {sizes(c), 0, initial_temperature(c)};
  if (const double particles = poured_particles(spec); particles > kMaximumParticles) {
    const config::Setting* length = c.find("bed.length");
    throw config::InputError(
        length->origin == config::Origin::file ? length->where
                                               : config::Location{c.source_file(), 0, 0},
        "bed.length",
        fmt::format("a {:.3g} x {:.3g} mm bed with {:.3g} mm layers would be poured with about "
                    "{:.3g} particles, more than the {:.3g} a run may hold; simulate a smaller "
                    "bed or a coarser powder",
                    spec.bed.length * 1e3, spec.bed.width * 1e3, spec.bed.layer_thickness * 1e3,
                    particles, kMaximumParticles));
  }
  spec.stages = stages(c);
  spec.mesh_walls = mesh_walls(c, spec);
  spec.layers = layer_count(c);
  spec.gravity = c.real("bed.gravity");
  spec.seed = static_cast<std::uint64_t>(
      c.integer(c.has_value("campaign.seed") ? "campaign.seed" : "powder.seed"));
  thermal(c, spec);
  if (auto t = c.optional_real("output.timeseries_interval")) spec.sample_interval = *t;
  if (auto t = c.optional_real("output.snapshot_interval")) spec.snapshot_interval = *t;
  if (const double bytes = snapshot_bytes(spec); bytes > kMaximumSnapshotBytes) {
    config::reject_at(
        c, "output.snapshot_interval",
        fmt::format("the particle snapshots would take about {:.3g} GB, more than the {:g} GB a "
                    "run may write; take a longer interval",
                    bytes * 1e-9, kMaximumSnapshotBytes * 1e-9));
  }
  setup.time_step = mechanics_step(c, spec);
  if (const std::optional<std::filesystem::path> file = powder_file(c)) {
    const std::filesystem::path& path = *file;
    config::check_bounded(path, config::kMaximumDataBytes, where_of(c, "powder.file"),
                          "powder.file");
    try {
      setup.initial_particles = engine::read_particle_csv(
          path, {spec.materials[0].density, spec.powder.initial_temperature, 0});
    } catch (const std::exception& e) {
      config::reject_at(c, "powder.file", e.what());
    }
    check_given_particles(c, *setup.initial_particles, spec.bed);
    setup.start.stage = first_thermal_stage(spec);
  }
  return setup;
}

}  // namespace dmls::simulation
