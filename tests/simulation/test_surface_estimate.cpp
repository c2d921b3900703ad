// The surface beam's temperature estimate (study/simulation/plausibility.hpp), which warns of
// boiling before anything runs, against a simulated bed: the hottest particle of the scanned
// region under a gaussian beam, below the melting range, in mechanics and heat as the campaign
// runs them.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <variant>

#include "campaign/plan/study_schema.hpp"
#include "config/loader.hpp"
#include "simulation/bed_statistics.hpp"
#include "simulation/plausibility.hpp"
#include "simulation/run_simulation.hpp"

namespace dmls::simulation {
namespace {

namespace fs = std::filesystem;

// The quickstart's powder, beam and hatch on a smaller bed, at a power that keeps the hottest
// particle below the solidus (1677 K), where the estimate has no latent heat to spread.
TEST(SurfaceEstimate, MeetsTheHottestParticleOfASimulatedBed) {
  const std::string input = R"([material]
preset = "15-5PH"
mechanics_youngs_modulus = "5 MPa"

[bed]
length = "0.4 mm"
width = "0.4 mm"
layer_thickness = "0.1 mm"

[laser]
source = "gaussian"
absorptivity = 0.35
spot_diameter = "100 um"
margin = "0.05 mm"
power = "15 W"
speed = "900 mm/s"
hatch = "0.08 mm"
)";
  const config::Config config = config::parse_input(input, "beam.toml", campaign::study_schema());
  const fs::path directory = fs::temp_directory_path() / "dmls_surface_estimate";
  fs::remove_all(directory);
  const SimulationResult result = run_simulation(config, directory, [](const std::string&) {});
  fs::remove_all(directory);
  const engine::LaserSpec* laser = nullptr;
  for (const engine::StageSpec& stage : result.spec.stages) {
    if (const auto* l = std::get_if<engine::LaserSpec>(&stage)) laser = l;
  }
  ASSERT_NE(laser, nullptr);
  double hottest = 0.0;
  for (std::size_t i = 0; i < result.particles.size(); ++i) {
    if (!in_region(result.particles.position[i], laser->scan.area)) continue;
    hottest = std::max(hottest, result.particles.peak_temperature[i]);
  }
  const double initial = result.spec.powder.initial_temperature;
  const double estimate = surface_temperature_estimate(result.spec, *laser);
  ASSERT_LT(estimate, result.spec.materials[0].solidus);
  // The estimate is the line centre's fluence kept in one particle: no conduction, the particle
  // under the centre. The hottest simulated particle loses a little to its contacts and sits off
  // the centre by up to a radius; on the quickstart's 96 runs its rise was 0.96-1.01 of the
  // estimate's.
  EXPECT_NEAR(hottest - initial, estimate - initial, 0.1 * (estimate - initial))
      << "hottest " << hottest << " K, estimated " << estimate << " K";
}

}  // namespace
}  // namespace dmls::simulation
