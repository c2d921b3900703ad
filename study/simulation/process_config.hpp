#pragma once
// From a validated input file to the engine's ProcessSpec.
//
// The loader has already checked every key's type, unit and range and the cross-key rules; this
// maps the keys onto the engine's value types (SI units throughout), fills the reference cycle
// when the file names no stages, and chooses the mechanics time step (15 % of the Rayleigh time
// unless time.step is given; a given step is checked against it).

#include <filesystem>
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
/// could not check is unusable (an unreadable powder.file, a refused time step, a bed that would
/// hold more than kMaximumParticles).
ProcessSetup process_setup(const config::Config& config);

/// The distance the scan rectangle keeps from the bed's sides (laser.margin), m.
double scan_margin(const config::Config& config);

/// The bed given as a file (powder.file, resolved against the input's folder); unset: the run
/// pours its own.
std::optional<std::filesystem::path> powder_file(const config::Config& config);

/// The laser stage's settings (laser.*, with the scan rectangle inside bed.length and bed.width):
/// the one reading of the [laser] keys, which the process setup, the design checks and a
/// campaign's derived columns share.
engine::LaserSpec laser_spec(const config::Config& config);

/// The bed's box, layer and plate (bed.*).
engine::BedSpec bed_spec(const config::Config& config);

/// How many layers the cycle runs (bed.layers).
int layer_count(const config::Config& config);

/// Whether making the bed conducts heat (docs/process-model.md): mechanics conduct, and the
/// powder is poured at another temperature than a conducting plate, or read from a file (which
/// may carry temperatures). Then the thermal inputs shape the bed too.
bool making_the_bed_conducts_heat(const config::Config& config);

/// The most particles a bed may be poured with: 5 million, beyond any bed this machine class
/// simulates in a day (the largest benchmark bed holds 1.5 million); a 1 m long reference bed of
/// 30 um powder (10 million) took 4.7 GB within a minute and then exhausted the memory.
inline constexpr double kMaximumParticles = 5e6;

/// About how many particles the deposit of one layer pours: its solid volume onto the plate
/// (engine::poured_solid_volume, the one rule the deposit itself follows) over the powder's mean
/// particle volume (the reference bed: 17,870 against 17,877 poured).
double poured_particles(const engine::ProcessSpec& spec);

/// Whether `stage` is a thermal one (laser, hold, cool): neither deposit nor recoat.
bool is_thermal_stage(const engine::StageSpec& stage);

/// The first stage index of a layer that is neither deposit nor recoat.
std::size_t first_thermal_stage(const engine::ProcessSpec& spec);

}  // namespace dmls::simulation
