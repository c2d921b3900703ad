// powder.seed: the seed of a single simulation's pour, refused in a campaign, whose beds take
// theirs from campaign.seed.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "campaign/plan/campaign_plan.hpp"
#include "campaign/tiny_campaign.hpp"
#include "config/config_support.hpp"
#include "simulation/process_config.hpp"

namespace dmls::config {
namespace {

using testing::parse;
using testing::problems_of;

std::uint64_t seed_of(const Config& c) {
  return simulation::process_setup(c).spec.seed;
}

TEST(PowderSeed, ASimulationPoursWithItsSeedAndTheDefaultIsTheSchemas) {
  const std::string run = dmls::testing::tiny_simulation();
  EXPECT_EQ(seed_of(parse(run)), static_cast<std::uint64_t>(std::get<std::int64_t>(
                                     *parse(run).schema().find_key("powder.seed")->default_value)));
  std::string seeded = run;
  seeded.insert(seeded.find("[powder]") + 9, "seed = 7\n");
  EXPECT_EQ(seed_of(parse(seeded)), 7u);
  // Another seed, another bed: a stored bed of seed 1 is not reused for seed 7.
  EXPECT_NE(campaign::bed_fingerprint(parse(seeded)), campaign::bed_fingerprint(parse(run)));
}

TEST(PowderSeed, ACampaignRefusesItAtItsLine) {
  std::string text = dmls::testing::tiny_campaign(2);
  const std::size_t at = text.find("[powder]") + 9;
  text.insert(at, "seed = 7\n");
  const std::vector<Diagnostic> refused = problems_of(text);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].key, "powder.seed");
  EXPECT_EQ(refused[0].where.line,
            1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n')));
  EXPECT_NE(refused[0].message.find("campaign.seed"), std::string::npos) << refused[0].message;
}

TEST(PowderSeed, ACalibrationRefusesItToo) {
  std::string text = dmls::testing::tiny_simulation();
  text.insert(text.find("[powder]") + 9, "seed = 7\n");
  text +=
      "\n[calibration]\nsamples = 4\n\n[[calibration.parameter]]\nkey = \"laser.absorptivity\"\n"
      "min = 0.2\nmax = 0.8\n\n[[calibration.observation]]\nresponse = \"absorbed_energy\"\n"
      "at = \"laser.power = 150 W\"\nvalue = \"0.06 J\"\nuncertainty = \"0.001 J\"\n";
  const std::vector<Diagnostic> refused = problems_of(text);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].key, "powder.seed");
  EXPECT_NE(refused[0].message.find("calibration.seed"), std::string::npos) << refused[0].message;
}

}  // namespace
}  // namespace dmls::config
