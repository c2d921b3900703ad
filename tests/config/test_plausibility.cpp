// Plausibility warnings (issue 26): physics the model would clamp silently or cannot represent
// (a surface beam that boils the powder), a laser that barely heats, and the snapshot volume, each
// located at the key to change.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "campaign/plan/study_schema.hpp"
#include "config/loader.hpp"
#include "engine/io/snapshot_hdf5.hpp"
#include "simulation/plausibility.hpp"
#include "simulation/process_config.hpp"

namespace dmls::simulation {
namespace {

config::Config parse(const std::string& text) {
  return config::parse_input(text, "case.toml", dmls::campaign::study_schema());
}

std::vector<config::Diagnostic> warnings_of(const std::string& text) {
  const config::Config c = parse(text);
  return plausibility_warnings(c, process_setup(c).spec);
}

bool mentions(const std::vector<config::Diagnostic>& warnings, const std::string& key,
              const std::string& words) {
  for (const config::Diagnostic& w : warnings) {
    if (w.key == key && w.message.find(words) != std::string::npos) return true;
  }
  return false;
}

TEST(Plausibility, TheReferenceCaseDrawsNoWarning) {
  EXPECT_TRUE(warnings_of("[laser]\nsource = \"rosenthal\"\n").empty());
  EXPECT_TRUE(warnings_of("[laser]\nsource = \"gaussian\"\nabsorptivity = 0.35\n"
                          "power = \"25 W\"\nspeed = \"1000 mm/s\"\nhatch = \"0.08 mm\"\n")
                  .empty());
}

// A deposit a thermal stage follows directly is frozen while it still compacts, unless it settles
// as slowly as a recoat leaves the bed (docs/process-model.md).
TEST(Plausibility, ADepositFrozenBeforeItIsAtRestIsNamedAtItsSettleSpeed) {
  const std::string rosenthal = "[laser]\nsource = \"rosenthal\"\n";
  const std::string deposit = rosenthal + "[[stage]]\ntype = \"deposit\"\n";
  const std::vector<config::Diagnostic> by_default =
      warnings_of(deposit + "[[stage]]\ntype = \"laser\"\n");
  ASSERT_EQ(by_default.size(), 1u);
  EXPECT_TRUE(mentions(by_default, "stage[1].type", "slower than 1 mm/s"));
  EXPECT_TRUE(mentions(by_default, "stage[1].type", "set settle_speed = \"0.2 mm/s\" here"));
  EXPECT_TRUE(
      mentions(warnings_of(deposit + "settle_speed = \"2 mm/s\"\n[[stage]]\ntype = \"hold\"\n"),
               "stage[1].settle_speed", "stage 2 (hold)"));
  EXPECT_TRUE(
      warnings_of(deposit + "settle_speed = \"0.2 mm/s\"\n[[stage]]\ntype = \"laser\"\n").empty());
  // A recoat between them leaves the bed at rest.
  EXPECT_TRUE(
      warnings_of(deposit + "[[stage]]\ntype = \"recoat\"\n[[stage]]\ntype = \"laser\"\n").empty());
}

// The estimate is the energy under a line centre kept in a particle's volume behind its projected
// area: h(T) - h(T0) = 1.5 F / (rho d). For a hatch far below the spot the lines' sum F is the
// hatched area's mean eta P / (v h) (the Poisson sum of the gaussian differs by e^-(pi w / h)^2 /
// 2); for a hatch far beyond it, one line's centre: eta P sqrt(2 / pi) / (w v) for the gaussian, 2
// eta P / (pi R v) for the tophat. With a constant heat capacity and no latent heat the temperature
// is T0 + 1.5 F / (rho c d); latent heat lowers it by L / c once past the liquidus.
TEST(Plausibility, TheSurfaceEstimateIsTheFluenceKeptInAParticle) {
  const auto input = [](const std::string& source, const std::string& hatch,
                        const std::string& latent_heat) {
    return fmt::format(
        "[material]\nlatent_heat = \"{}\"\n[laser]\nsource = \"{}\"\nabsorptivity = 0.35\n"
        "power = \"40 W\"\nspeed = \"900 mm/s\"\nhatch = \"{}\"\nspot_diameter = \"100 um\"\n"
        "[powder]\ndiameter = \"30 um\"\n",
        latent_heat, source, hatch);
  };
  const auto estimate = [](const std::string& text) {
    const engine::ProcessSpec spec = process_setup(parse(text)).spec;
    for (const engine::StageSpec& stage : spec.stages) {
      if (const auto* laser = std::get_if<engine::LaserSpec>(&stage)) {
        return surface_temperature_estimate(spec, *laser);
      }
    }
    throw std::logic_error("no laser stage");
  };
  const engine::ProcessSpec spec = process_setup(parse(input("gaussian", "5 um", "0 J/kg"))).spec;
  const engine::Material& steel = spec.materials.at(0);
  ASSERT_TRUE(steel.heat_capacity_table.empty());
  const double initial = spec.powder.initial_temperature;
  const double absorbed = 0.35 * 40.0;
  const double per_fluence = 1.5 / (steel.density * 30e-6 * steel.heat_capacity);  // K m^2 / J
  const double mean = absorbed / (0.9 * 5e-6);
  EXPECT_NEAR(estimate(input("gaussian", "5 um", "0 J/kg")), initial + per_fluence * mean,
              1e-9 * per_fluence * mean);
  const double gaussian_line = absorbed * std::sqrt(2.0 / std::numbers::pi) / (50e-6 * 0.9);
  EXPECT_NEAR(estimate(input("gaussian", "1 mm", "0 J/kg")), initial + per_fluence * gaussian_line,
              1e-9 * per_fluence * gaussian_line);
  const double tophat_line = 2.0 * absorbed / (std::numbers::pi * 50e-6 * 0.9);
  EXPECT_NEAR(estimate(input("tophat", "1 mm", "0 J/kg")), initial + per_fluence * tophat_line,
              1e-9 * per_fluence * tophat_line);
  // A ring of radii 30 and 50 um: the line centre's chords 2 (R - R_i) over the annulus' area
  // pi (R^2 - R_i^2), 2 eta P / (pi (R + R_i) v) for one line; for a fine hatch the lines' sum is
  // the hatched mean, as every profile's (its line profile integrates to eta P / v).
  const auto ring = [&](const std::string& hatch) {
    std::string text = input("ring", hatch, "0 J/kg");
    const std::string spot = "spot_diameter = \"100 um\"\n";
    return text.replace(text.find(spot), spot.size(), spot + "ring_inner_diameter = \"60 um\"\n");
  };
  const double ring_line = 2.0 * absorbed / (std::numbers::pi * 80e-6 * 0.9);
  EXPECT_NEAR(estimate(ring("1 mm")), initial + per_fluence * ring_line,
              1e-9 * per_fluence * ring_line);
  EXPECT_NEAR(estimate(ring("5 um")), initial + per_fluence * mean, 0.01 * per_fluence * mean);
  // Neighbouring lines add to a line's centre: a hatch of the spot radius gets more than one line.
  EXPECT_GT(estimate(input("gaussian", "50 um", "0 J/kg")),
            estimate(input("gaussian", "1 mm", "0 J/kg")) + 100.0);
  EXPECT_NEAR(estimate(input("gaussian", "1 mm", "270 kJ/kg")),
              initial + per_fluence * gaussian_line - 270e3 / steel.heat_capacity,
              1e-9 * per_fluence * gaussian_line);
}

// A gaussian beam at the schema's 300 W, 800 mm/s and 0.1 mm puts some 18,000 K into the top
// particles (the quickstart's former design box boiled at every point): named at the
// power, with the power that stays below the boiling point.
TEST(Plausibility, ASurfaceBeamThatWouldBoilThePowderIsNamedAtThePower) {
  const std::vector<config::Diagnostic> w =
      warnings_of("[laser]\nsource = \"gaussian\"\nabsorptivity = 0.35\n");
  ASSERT_TRUE(mentions(w, "laser.power", "past the boiling point (3134 K)")) << w.size();
  // The power it names is where the estimate reaches the boiling point.
  const std::string& message = w.front().message;
  const std::size_t at = message.find("about ", message.find("be physical"));
  ASSERT_NE(at, std::string::npos) << message;
  const double limit = std::stod(message.substr(at + 6));
  const std::string at_limit = "[laser]\nsource = \"gaussian\"\nabsorptivity = 0.35\npower = \"";
  EXPECT_TRUE(mentions(warnings_of(at_limit + fmt::format("{} W\"\n", 1.01 * limit)), "laser.power",
                       "boiling point"));
  EXPECT_TRUE(warnings_of(at_limit + fmt::format("{} W\"\n", 0.99 * limit)).empty());
  // In the unit the power was written in.
  const std::vector<config::Diagnostic> in_kilowatts = warnings_of(at_limit + "0.3 kW\"\n");
  ASSERT_FALSE(in_kilowatts.empty());
  EXPECT_NE(in_kilowatts.front().message.find(fmt::format("about {:.3g} kW or less", limit / 1e3)),
            std::string::npos)
      << in_kilowatts.front().message;
}

TEST(Plausibility, ARosenthalFieldCappedOverMostOfItsSpotIsNamedAtThePower) {
  const std::vector<config::Diagnostic> w =
      warnings_of("[laser]\nsource = \"rosenthal\"\npower = \"1e6 W\"\n");
  ASSERT_TRUE(mentions(w, "laser.power", "reaches its cap"));
  EXPECT_EQ(w.front().where.line, 3);
  // A surface source is not capped: it boils the powder instead.
  const std::vector<config::Diagnostic> surface =
      warnings_of("[laser]\nsource = \"gaussian\"\npower = \"1e6 W\"\n");
  EXPECT_FALSE(mentions(surface, "laser.power", "reaches its cap"));
  EXPECT_TRUE(mentions(surface, "laser.power", "past the boiling point"));
}

TEST(Plausibility, CappedFractionGrowsWithPowerTowardsTheWholeSpot) {
  engine::RosenthalSource field{300.0, 22.6, 22.6 / (7800.0 * 460.0), 0.8, 294.16, 1713.15, 150e-6,
                                30e-6, 15e-6};
  const double reference = field.capped_fraction();
  field.absorbed_power = 1e6;
  const double huge = field.capped_fraction();
  field.absorbed_power = 1e-3;
  EXPECT_EQ(field.capped_fraction(), 0.0);
  EXPECT_GT(reference, 0.0);
  EXPECT_LT(reference, kCappedSpotShare);
  EXPECT_GT(huge, kCappedSpotShare);
  EXPECT_LE(huge, 1.0);
}

TEST(Plausibility, ALaserThatBarelyWarmsTheSurfaceIsNamed) {
  EXPECT_TRUE(mentions(warnings_of("[laser]\nsource = \"gaussian\"\npower = \"0.01 W\"\n"),
                       "laser.power", "barely heats the bed"));
}

TEST(Plausibility, SnapshotVolumeIsWarnedAboutAndRefusedAboveItsLimit) {
  EXPECT_EQ(engine::snapshot_bytes_per_particle(), 9u * 8 + 7u * 8 + 1 + 8 + 4);
  EXPECT_TRUE(warnings_of("[output]\nsnapshot_interval = \"1 ms\"\n").empty());
  const std::vector<config::Diagnostic> many =
      warnings_of("[output]\nsnapshot_interval = \"10 us\"\n");
  ASSERT_TRUE(mentions(many, "output.snapshot_interval", "GB"));
  EXPECT_EQ(many.front().where.line, 2);
  try {
    process_setup(parse("[output]\nsnapshot_interval = \"1e-12 s\"\n"));
    ADD_FAILURE() << "a picosecond snapshot interval was accepted";
  } catch (const config::InputError& refused) {
    ASSERT_EQ(refused.diagnostics().size(), 1u);
    EXPECT_EQ(refused.diagnostics()[0].key, "output.snapshot_interval");
    EXPECT_EQ(refused.diagnostics()[0].where.line, 2);
    EXPECT_NE(refused.diagnostics()[0].message.find("100 GB"), std::string::npos);
  }
}

TEST(ProcessSetup, ADistributionTheEngineRefusesIsALocatedRefusal) {
  // A lognormal powder truncated to a window it almost never draws from: the loader's ranges
  // and the consistency rules pass it, the engine's own check of the distribution refuses it;
  // that refusal is an InputError at the distribution's line, not an escaped exception.
  const config::Config c = parse(
      "[powder]\ndistribution = \"lognormal\"\ndiameter = \"30 um\"\nlog_sd = 0.05\n"
      "diameter_min = \"100 um\"\ndiameter_max = \"101 um\"\n");
  try {
    process_setup(c);
    ADD_FAILURE() << "accepted";
  } catch (const config::InputError& refused) {
    ASSERT_FALSE(refused.diagnostics().empty());
    EXPECT_EQ(refused.diagnostics()[0].key, "powder.distribution");
    EXPECT_NE(refused.diagnostics()[0].format().find("case.toml:2:"), std::string::npos)
        << refused.diagnostics()[0].format();
  }
}

}  // namespace
}  // namespace dmls::simulation
