// What the progress display shows of a running point: the stage it is in, told as each begins.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "campaign/plan/study_schema.hpp"
#include "campaign/tiny_campaign.hpp"
#include "config/loader.hpp"
#include "simulation/run_simulation.hpp"

namespace {

namespace fs = std::filesystem;

TEST(PointStages, EachStageIsToldAsItBegins) {
  const std::string input = dmls::testing::tiny_simulation();
  const dmls::config::Config config =
      dmls::config::parse_input(input, "tiny.toml", dmls::campaign::study_schema());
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
