#pragma once
// The materials and settings the engine tests build their cases from.
//
// The engine's structs hold no defaults for what a user chooses (engine/unset.hpp): each test
// states its own. These are the values most tests start from and change what they examine.

#include "benchmark_powder.hpp"
#include "engine/material.hpp"
#include "engine/process/process_spec.hpp"
#include "engine/thermal/thermal_solver.hpp"

namespace dmls::testing {

/// A 15-5 PH steel with its true modulus in the mechanics as well, no melting and no radiation:
/// the benchmark problem's powder (bench/benchmark_powder.hpp) unsoftened.
inline engine::Material steel() {
  engine::Material m = bench::benchmark_powder();
  m.mechanics_youngs_modulus = m.youngs_modulus;
  return m;
}

/// Room temperature, K: the plate's, the powder's and the ambient temperature of the tests.
inline constexpr double kRoomTemperature = bench::kRoomTemperature;

/// Contact conduction only, radiating (when a test turns radiation on) to a room-temperature
/// surrounding; the gas and radiation paths' lens 0.2 of a radius.
inline engine::ThermalSettings thermal_settings() {
  engine::ThermalSettings s;
  s.paths.lens = 0.2;
  s.ambient_temperature = kRoomTemperature;
  return s;
}

/// The reference model's bed, the benchmark's: 1.8 x 0.9 mm, side walls 0.6 mm high, a 0.2 mm
/// layer, the plate at room temperature.
inline engine::BedSpec bed() {
  return bench::benchmark_bed();
}

/// A 300 W beam of 300 um, all of it absorbed, on 0.1 mm hatches at 0.8 m/s (the scan area is
/// the test's).
inline engine::LaserSpec laser() {
  engine::LaserSpec l;
  l.power = 300.0;
  l.absorptivity = 1.0;
  l.spot_diameter = 300e-6;
  l.scan.hatch = 1e-4;
  l.scan.speed = 0.8;
  l.scan.jump_speed = 7.0;
  l.scan.hatch_angle = 0.0;
  l.layer_rotation = 0.0;
  return l;
}

/// A blade at 0.1 m/s, the bed then settling until its RMS speed is below 0.2 mm/s (at most
/// 50 ms).
inline engine::RecoatSpec recoat() {
  return engine::RecoatSpec{.blade_speed = 0.1, .settle_speed = 2e-4, .max_settle = 0.05};
}

/// A process on bed() of 30 um steel() powder at room temperature under 9.81 m/s^2, with a
/// mechanics step of 5e-7 s and thermal steps of half the stable one; no stages yet.
inline engine::ProcessSpec process_spec() {
  engine::ProcessSpec spec;
  spec.materials = {steel()};
  spec.bed = bed();
  spec.powder.sizes = engine::SizeDistribution::mono(30e-6);
  spec.powder.initial_temperature = kRoomTemperature;
  spec.gravity = 9.81;
  spec.mechanics_step = 5e-7;
  spec.thermal_safety = 0.5;
  spec.thermal = thermal_settings();
  return spec;
}

}  // namespace dmls::testing
