// Plausibility warnings (issue 26): physics the model would clamp silently, energy densities far
// outside a laser process, and the snapshot volume, each located at the key to change.

#include <gtest/gtest.h>

#include <string>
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
  EXPECT_TRUE(warnings_of("[laser]\nsource = \"gaussian\"\nabsorptivity = 0.35\n").empty());
}

TEST(Plausibility, ARosenthalFieldCappedOverMostOfItsSpotIsNamedAtThePower) {
  const std::vector<config::Diagnostic> w =
      warnings_of("[laser]\nsource = \"rosenthal\"\npower = \"1e6 W\"\n");
  ASSERT_TRUE(mentions(w, "laser.power", "reaches its cap"));
  EXPECT_EQ(w.front().where.line, 3);
  // A surface source is not capped: only the energy density is out of the window there.
  const std::vector<config::Diagnostic> surface =
      warnings_of("[laser]\nsource = \"gaussian\"\npower = \"1e6 W\"\n");
  EXPECT_FALSE(mentions(surface, "laser.power", "reaches its cap"));
  EXPECT_TRUE(mentions(surface, "laser.power", "far above the process window"));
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

TEST(Plausibility, EnergyDensitiesFarBelowTheWindowAreNamed) {
  EXPECT_TRUE(mentions(warnings_of("[laser]\nsource = \"gaussian\"\npower = \"0.1 W\"\n"),
                       "laser.power", "far below the process window"));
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
