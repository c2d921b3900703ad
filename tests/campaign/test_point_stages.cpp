// What the progress display shows of a running point: the stage it is in, told as each begins.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "campaign/tiny_campaign.hpp"
#include "config/loader.hpp"
#include "simulation/run_simulation.hpp"

namespace {

namespace fs = std::filesystem;

TEST(PointStages, EachStageIsToldAsItBegins) {
  // The tiny campaign's simulation input, without its [campaign] and [design] sections.
  const std::string campaign = dmls::testing::tiny_campaign(2);
  const std::size_t start = campaign.find("[material]");
  const std::string input = campaign.substr(start, campaign.find("[design]") - start);
  const dmls::config::Config config = dmls::config::parse_input(input, "tiny.toml");
  const fs::path directory = fs::temp_directory_path() / "dmls_point_stages";
  fs::remove_all(directory);
  std::vector<std::string> stages;
  dmls::simulation::run_simulation(
      config, directory, [](const std::string&) {}, {},
      [&stages](const std::string& stage) { stages.push_back(stage); });
  fs::remove_all(directory);
  EXPECT_EQ(stages, (std::vector<std::string>{"deposit, layer 1", "recoat, layer 1",
                                              "laser, layer 1", "hold, layer 1"}));
}

}  // namespace
