#include "simulation/plausibility.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <type_traits>

#include "config/units.hpp"
#include "engine/io/snapshot_hdf5.hpp"
#include "engine/thermal/enthalpy_curve.hpp"
#include "simulation/process_config.hpp"

namespace dmls::simulation {

namespace {

/// The longest a stage of `spec` lasts in simulated time, s.
double longest_duration(const engine::ProcessSpec& spec, const engine::StageSpec& stage) {
  return std::visit(
      [&](const auto& s) -> double {
        using Stage = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<Stage, engine::DepositSpec>) {
          return s.max_duration;
        } else if constexpr (std::is_same_v<Stage, engine::RecoatSpec>) {
          return spec.bed.length / s.blade_speed + s.max_settle;
        } else if constexpr (std::is_same_v<Stage, engine::LaserSpec>) {
          return engine::ScanPath(s.scan).duration();
        } else if constexpr (std::is_same_v<Stage, engine::HoldSpec>) {
          return s.duration;
        } else if constexpr (std::is_same_v<Stage, engine::CoolSpec>) {
          return s.max_duration;
        } else {
          static_assert(engine::kNoBranchFor<Stage>, "a stage without its duration");
        }
      },
      stage);
}

/// The absorbed energy per unit area under a scan line's centre after the whole hatch, J/m^2:
/// the line profile g(y), the beam's intensity integrated along the line over its speed, summed
/// over the lines at k h. gaussian (1/e^2 radius w): g(y) = eta P sqrt(2 / pi) / (w v)
/// exp(-2 y^2 / w^2); tophat (radius R): g(y) = 2 eta P sqrt(R^2 - y^2) / (pi R^2 v); ring (radii
/// R_i < R): the chords of the two circles, g(y) = 2 eta P (sqrt(R^2 - y^2) - sqrt(R_i^2 - y^2))
/// / (pi (R^2 - R_i^2) v), each root 0 beyond its circle. For a hatch
/// well below the spot the sum is the hatched area's mean eta P / (v h); for a hatch beyond it,
/// the single line's centre.
double line_centre_fluence(const engine::LaserSpec& laser) {
  const double radius = 0.5 * laser.spot_diameter;
  const double absorbed = laser.absorptivity * laser.power;
  const double speed = laser.scan.speed;
  const bool gaussian = laser.source == engine::SourceKind::gaussian;
  const double reach = gaussian ? 4.0 * radius : radius;  // e^-32 of the centre beyond 4 w
  const auto line = [&](double y) {
    if (gaussian) {
      return absorbed * std::sqrt(2.0 / std::numbers::pi) / (radius * speed) *
             std::exp(-2.0 * y * y / (radius * radius));
    }
    if (laser.source == engine::SourceKind::ring) {
      const double inner = 0.5 * laser.ring_inner_diameter;
      const auto half_chord = [&](double r) { return std::sqrt(std::max(r * r - y * y, 0.0)); };
      return 2.0 * absorbed * (half_chord(radius) - half_chord(inner)) /
             (std::numbers::pi * (radius * radius - inner * inner) * speed);
    }
    return std::abs(y) >= radius ? 0.0
                                 : 2.0 * absorbed * std::sqrt(radius * radius - y * y) /
                                       (std::numbers::pi * radius * radius * speed);
  };
  double fluence = line(0.0);
  for (int k = 1; k * laser.scan.hatch < reach; ++k) fluence += 2.0 * line(k * laser.scan.hatch);
  return fluence;
}

/// The specific enthalpy a surface particle under a line centre takes up from one layer's scan,
/// J/kg (see surface_temperature_estimate).
double surface_enthalpy(const engine::ProcessSpec& spec, const engine::LaserSpec& laser) {
  const engine::Material& material = spec.materials.at(spec.powder.material);
  return 1.5 * line_centre_fluence(laser) /
         (material.density * spec.powder.sizes.value().mean_volume_diameter());
}

/// A deposit that a thermal stage follows directly leaves a heap that still compacts, and the
/// thermal stages freeze it that way: a bed at rest is one settled as slowly as a recoat leaves
/// it (stage.rest_speed, docs/process-model.md). A warning at the first such deposit; none when
/// a given bed (powder.file) starts the only layer at its first thermal stage.
std::optional<config::Diagnostic> deposit_frozen_moving(const config::Config& c,
                                                        const engine::ProcessSpec& spec) {
  if (powder_file(c) && spec.layers == 1) return std::nullopt;
  const double at_rest = std::get<double>(*c.schema().find_key("stage.rest_speed")->default_value);
  for (std::size_t i = 0; i + 1 < spec.stages.size(); ++i) {
    const auto* deposit = std::get_if<engine::DepositSpec>(&spec.stages[i]);
    if (deposit == nullptr || !is_thermal_stage(spec.stages[i + 1]) ||
        deposit->settle_speed <= at_rest) {
      continue;
    }
    const std::string speed = config::entry_key("stage", i + 1, "settle_speed");
    const config::Setting* written = c.find(speed);
    const bool from_file = written != nullptr && written->origin == config::Origin::file;
    const std::string rest = config::quantity_text(at_rest, "", "m/s");
    return config::diagnostic_at(
        c, from_file ? speed : config::entry_key("stage", i + 1, "type"),
        fmt::format("stage {} ({}) freezes this deposit's heap once it moves slower than {}, "
                    "while it still compacts; a recoat leaves its bed at rest, below {}: set "
                    "settle_speed = \"{}\" here",
                    i + 2, c.text(config::entry_key("stage", i + 2, "type")),
                    c.shown(speed, deposit->settle_speed), rest, rest));
  }
  return std::nullopt;
}

}  // namespace

double surface_temperature_estimate(const engine::ProcessSpec& spec,
                                    const engine::LaserSpec& laser) {
  const engine::EnthalpyCurve curve(spec.materials.at(spec.powder.material));
  return curve.temperature(curve.enthalpy(spec.powder.initial_temperature) +
                           surface_enthalpy(spec, laser));
}

double snapshot_bytes(const engine::ProcessSpec& spec) {
  double snapshots = 0.0;
  for (const engine::StageSpec& stage : spec.stages) {
    snapshots += 1.0;
    if (std::isfinite(spec.snapshot_interval)) {
      snapshots += std::floor(longest_duration(spec, stage) / spec.snapshot_interval);
    }
  }
  return snapshots * spec.layers * poured_particles(spec) *
         static_cast<double>(engine::snapshot_bytes_per_particle());
}

std::vector<config::Diagnostic> plausibility_warnings(const config::Config& c,
                                                      const engine::ProcessSpec& spec) {
  std::vector<config::Diagnostic> out;
  for (const engine::StageSpec& stage : spec.stages) {
    const auto* laser = std::get_if<engine::LaserSpec>(&stage);
    if (laser == nullptr) continue;
    if (laser->source == engine::SourceKind::rosenthal) {
      const engine::RosenthalSource field = engine::rosenthal_source(spec, *laser);
      const double capped = field.capped_fraction();
      if (capped > kCappedSpotShare) {
        out.push_back(config::diagnostic_at(
            c, "laser.power",
            fmt::format("the Rosenthal field reaches its cap ({:.0f} K, laser.max_temperature) "
                        "over {:.0f} % of the {:.0f} um spot: the source imposes the cap there "
                        "whatever the power, so more power changes little",
                        field.max_temperature, 100.0 * capped, laser->spot_diameter * 1e6)));
      }
      break;  // the field imposes temperatures, capped: no boiling to foresee
    }
    const double initial = spec.powder.initial_temperature;
    const double surface = surface_temperature_estimate(spec, *laser);
    const engine::Material& material = spec.materials.at(spec.powder.material);
    if (surface > material.boiling_point) {
      // The enthalpy taken up is proportional to the power: the power that brings the surface
      // to the boiling point is the power times the share of the enthalpy it needs.
      const engine::EnthalpyCurve curve(material);
      const double share = (curve.enthalpy(material.boiling_point) - curve.enthalpy(initial)) /
                           surface_enthalpy(spec, *laser);
      out.push_back(config::diagnostic_at(
          c, "laser.power",
          fmt::format("the surface particles under the scan lines would reach about {:.0f} K, "
                      "past the boiling point ({:.0f} K): the model has no evaporation, so their "
                      "temperatures and the responses that follow from them would not be "
                      "physical; about {} or less stays below it at this speed and hatch",
                      surface, material.boiling_point,
                      c.shown("laser.power", laser->power * share, 3))));
    } else if (surface - initial < kBarelyWarmed) {
      out.push_back(config::diagnostic_at(
          c, "laser.power",
          fmt::format("the surface particles would warm by about {:.2g} K only: the laser barely "
                      "heats the bed (is the power's or the speed's unit right?)",
                      surface - initial)));
    }
    break;  // every layer's laser stage has the same settings
  }
  if (const auto still = deposit_frozen_moving(c, spec)) out.push_back(*still);
  const double bytes = snapshot_bytes(spec);
  if (bytes > kSnapshotWarningBytes) {
    out.push_back(config::diagnostic_at(
        c, "output.snapshot_interval",
        fmt::format("the particle snapshots will take about {:.3g} GB (refused above {:g} GB)",
                    bytes * 1e-9, kMaximumSnapshotBytes * 1e-9)));
  }
  return out;
}

}  // namespace dmls::simulation
