#pragma once
// From a validated input file to the engine's ProcessSpec.
//
// The loader has already checked every key's type, unit and range and the cross-key rules; this
// maps the keys onto the engine's value types (SI units throughout), fills the reference cycle
// when the file names no stages, and chooses the mechanics time step (15 % of the Rayleigh time
// unless time.step is given; a given step is checked against it).

#include <optional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "engine/particles.hpp"
#include "engine/process/process_run.hpp"
#include "engine/process/process_spec.hpp"
#include "engine/time_step_check.hpp"

namespace dmls::simulation {

struct ProcessSetup {
  engine::ProcessSpec spec;
  engine::TimeStepCheck time_step;  ///< the verdict on the mechanics step
  /// Particles read from powder.file, and where the run starts with them (after layer 1's
  /// mechanical stages); unset: the run starts from an empty plate.
  std::optional<engine::Particles> initial_particles;
  engine::ProcessPosition start;
};

/// Builds the setup; throws config::InputError naming the file and key when a value the schema
/// could not check is unusable (an unreadable powder.file, a refused time step).
ProcessSetup process_setup(const config::Config& config);

/// The first stage index of a layer that is neither deposit nor recoat.
std::size_t first_thermal_stage(const engine::ProcessSpec& spec);

}  // namespace dmls::simulation
