// A campaign's own settings (study/campaign/plan/campaign_settings.hpp): its name, description,
// seed and report switches as the schema resolves them, and where its store lives.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "campaign/plan/campaign_plan.hpp"
#include "campaign/plan/campaign_settings.hpp"
#include "campaign/plan/study_schema.hpp"
#include "config/loader.hpp"

namespace dmls::campaign {
namespace {

namespace fs = std::filesystem;

config::Config parse(const std::string& extra, const std::string& file = "studies/hatch.toml") {
  return config::parse_input(extra + R"(
[design]
method = "lhs"
samples = 4

[[design.factor]]
key = "laser.power"
min = "100 W"
max = "200 W"
)",
                             file, study_schema());
}

TEST(CampaignSettings, ResolvesTheSectionsWithTheSchemasDefaults) {
  const CampaignSettings named = campaign_settings(
      parse("[campaign]\nname = \"window\"\ndescription = \"Which hatch?\"\nseed = 12\n"
            "[report]\nparaview = false\n"));
  EXPECT_EQ(named.name, "window");
  EXPECT_EQ(named.description, "Which hatch?");
  EXPECT_EQ(named.seed, 12u);
  EXPECT_TRUE(named.report.html);
  EXPECT_TRUE(named.report.plots);
  EXPECT_FALSE(named.report.paraview);
  EXPECT_FALSE(named.directory.has_value());

  // Unnamed, the campaign takes its file's name, in the plan as on the command line.
  const config::Config unnamed = parse("[campaign]\nseed = 1\n");
  EXPECT_EQ(campaign_settings(unnamed).name, "hatch");
  EXPECT_EQ(make_plan(unnamed).name, "hatch");
  EXPECT_EQ(campaign_settings(unnamed).description, "");
}

// -o, else output.directory (the loader resolves it against the campaign file's folder), else
// out/<name>. Until 2026-12-24 a campaign ignored output.directory and wrote to out/<name>.
TEST(CampaignSettings, TheStoreIsTheCommandLinesElseTheInputsElseOutByName) {
  const CampaignSettings in_file =
      campaign_settings(parse("[campaign]\nname = \"window\"\n[output]\ndirectory = \"runs/a\"\n"));
  EXPECT_EQ(in_file.store(""), fs::path("studies/runs/a"));
  EXPECT_EQ(in_file.store("elsewhere"), fs::path("elsewhere"));
  const CampaignSettings by_name = campaign_settings(parse("[campaign]\nname = \"window\"\n"));
  EXPECT_EQ(by_name.store(""), fs::path("out/window"));
}

}  // namespace
}  // namespace dmls::campaign
