// Every word the schema offers for a choice the process setup maps onto the engine has its own
// meaning there: a word added to the schema and not to the mapping fails here instead of running
// as another choice.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "campaign/plan/study_schema.hpp"
#include "config/config_support.hpp"
#include "simulation/process_config.hpp"

namespace dmls::simulation {
namespace {

using config::testing::parse;

const std::vector<std::string>& choices_of(const std::string& key) {
  return campaign::study_schema().find_key(key)->choices;
}

/// The process `text` sets up (a campaign-free simulation input).
engine::ProcessSpec spec_of(const std::string& text) {
  return process_setup(parse(text)).spec;
}

const engine::LaserSpec& laser_of(const engine::ProcessSpec& spec) {
  for (const engine::StageSpec& stage : spec.stages) {
    if (const auto* laser = std::get_if<engine::LaserSpec>(&stage)) return *laser;
  }
  throw std::logic_error("no laser stage");
}

TEST(ProcessWords, EveryLaserWordHasAMeaningOfItsOwn) {
  for (const auto& [key, leaf] :
       {std::pair{"laser.source", "source"}, std::pair{"laser.pattern", "pattern"},
        std::pair{"laser.start_corner", "start_corner"}}) {
    std::set<int> meanings;
    for (const std::string& word : choices_of(key)) {
      // The ring source needs its inner diameter (below the schema's 300 um spot).
      const std::string needs = word == "ring" ? "ring_inner_diameter = \"100 um\"\n" : "";
      const engine::LaserSpec laser =
          laser_of(spec_of(std::string("[laser]\n") + leaf + " = \"" + word + "\"\n" + needs));
      const int meaning = std::string(leaf) == "source"    ? static_cast<int>(laser.source)
                          : std::string(leaf) == "pattern" ? static_cast<int>(laser.scan.pattern)
                                                           : static_cast<int>(laser.scan.corner);
      EXPECT_TRUE(meanings.insert(meaning).second) << key << " = " << word;
    }
    EXPECT_EQ(meanings.size(), choices_of(key).size()) << key;
  }
}

TEST(ProcessWords, EveryConductionModelAndStageTypeHasAMeaningOfItsOwn) {
  std::set<int> models;
  for (const std::string& word : choices_of("thermal.conduction")) {
    const engine::ProcessSpec spec = spec_of("[thermal]\nconduction = \"" + word + "\"\n");
    EXPECT_TRUE(models.insert(static_cast<int>(spec.conductance.model)).second) << word;
  }
  std::set<std::size_t> stages;
  for (const std::string& word : choices_of("stage.type")) {
    // A cool stage needs the temperature it cools to.
    const std::string needs = word == "cool" ? "end_temperature = \"400 K\"\n" : "";
    const engine::ProcessSpec spec =
        spec_of("[[stage]]\ntype = \"deposit\"\n[[stage]]\ntype = \"" + word + "\"\n" + needs);
    ASSERT_EQ(spec.stages.size(), 2u) << word;
    EXPECT_TRUE(stages.insert(spec.stages[1].index()).second) << word;
  }
  EXPECT_EQ(stages.size(), std::variant_size_v<engine::StageSpec>);
}

// How still the recoat leaves the bed is the input's: the schema's defaults in the reference
// cycle, the file's values where it sets them.
TEST(ProcessWords, TheRecoatSettlesToTheRestSpeedAndWithinTheTimeTheInputGives) {
  const auto recoat_of = [](const engine::ProcessSpec& spec) {
    return std::get<engine::RecoatSpec>(spec.stages.at(1));
  };
  const auto fallback = [](const char* key) {
    return std::get<double>(*campaign::study_schema().find_key(key)->default_value);
  };
  const engine::RecoatSpec reference = recoat_of(spec_of(""));
  EXPECT_EQ(reference.settle_speed, fallback("stage.rest_speed"));
  EXPECT_EQ(reference.max_settle, fallback("stage.max_settle"));
  const engine::RecoatSpec given =
      recoat_of(spec_of("[[stage]]\ntype = \"deposit\"\n[[stage]]\ntype = \"recoat\"\n"
                        "rest_speed = \"0.5 mm/s\"\nmax_settle = \"20 ms\"\n"));
  EXPECT_DOUBLE_EQ(given.settle_speed, 5e-4);
  EXPECT_DOUBLE_EQ(given.max_settle, 0.02);
  EXPECT_THROW(spec_of("[[stage]]\ntype = \"deposit\"\nrest_speed = \"1 mm/s\"\n"),
               config::InputError);
}

// The schema's default word and the engine's default value are one declaration, the registry's
// first entry: an empty input sets up what the engine's value types hold by default.
TEST(ProcessWords, AnEmptyInputSetsUpTheEnginesDefaultForEveryRegistry) {
  const auto fallback = [](const char* key) {
    return std::get<std::string>(*campaign::study_schema().find_key(key)->default_value);
  };
  EXPECT_EQ(fallback("laser.source"),
            engine::name_of(engine::kSourceKinds, engine::LaserSpec{}.source));
  EXPECT_EQ(fallback("laser.pattern"),
            engine::name_of(engine::kScanPatterns, engine::ScanSettings{}.pattern));
  EXPECT_EQ(fallback("laser.start_corner"),
            engine::name_of(engine::kStartCorners, engine::ScanSettings{}.corner));
  EXPECT_EQ(fallback("thermal.conduction"),
            engine::name_of(engine::kConductanceModels, engine::ConductanceSettings{}.model));
  EXPECT_EQ(fallback("contact.normal"),
            engine::name_of(engine::kNormalModels, engine::ContactModelChoice{}.normal));
  EXPECT_EQ(fallback("contact.rolling"),
            engine::name_of(engine::kRollingModels, engine::ContactModelChoice{}.rolling));
  const engine::ProcessSpec spec = spec_of("");
  const engine::LaserSpec& laser = laser_of(spec);
  EXPECT_EQ(laser.source, engine::LaserSpec{}.source);
  EXPECT_EQ(laser.scan.pattern, engine::ScanSettings{}.pattern);
  EXPECT_EQ(laser.scan.corner, engine::ScanSettings{}.corner);
  EXPECT_EQ(spec.conductance.model, engine::ConductanceSettings{}.model);
  EXPECT_EQ(spec.contact.normal, engine::ContactModelChoice{}.normal);
  EXPECT_EQ(spec.contact.rolling, engine::ContactModelChoice{}.rolling);
}

TEST(ProcessWords, EverySizeDistributionHasAMeaningOfItsOwn) {
  std::set<double> largest;
  for (const std::string& word : choices_of("powder.distribution")) {
    const std::string extra = word == "normal"
                                  ? "diameter_sd = \"5 um\"\ndiameter_max = \"41 um\"\n"
                              : word == "lognormal" ? "log_sd = 0.2\ndiameter_max = \"42 um\"\n"
                              : word == "table"     ? "table_diameters = [\"20 um\", \"43 um\"]\n"
                                                      "table_mass_fractions = [0.5, 0.5]\n"
                                                    : "";
    const engine::ProcessSpec spec = spec_of("[powder]\ndistribution = \"" + word + "\"\n" + extra);
    EXPECT_TRUE(largest.insert(spec.powder.sizes.value().max_diameter()).second) << word;
  }
}

}  // namespace
}  // namespace dmls::simulation
