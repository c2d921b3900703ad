// Tests of the campaign plots' data (reports/campaign_plots.hpp) on small stores written here: the
// temperature histories of a replicated campaign, one line per run from the run's own directory.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "csv/csv_reader.hpp"
#include "reports/campaign_files.hpp"
#include "reports/campaign_plots.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::reports::CampaignFiles;

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

/// A store of 2 points on 2 replicate beds, each run's history in its own directory, with a
/// temperature that names the run: 1000 id + 100 replicate + the sample.
class ReplicatedStore : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test: CTest runs them side by side.
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    files_.directory =
        fs::temp_directory_path() / (std::string("dmls_campaign_plots_") + test->name());
    fs::remove_all(files_.directory);
    std::string results = "id,replicate,kind,status\n";
    for (int id = 1; id <= 2; ++id) {
      for (int replicate = 1; replicate <= 2; ++replicate) {
        results += fmt::format("{},{},design,done\n", id, replicate);
        const fs::path run = files_.record_directory(id, replicate);
        fs::create_directories(run);
        std::ofstream series(run / "timeseries.csv");
        series << "time,stage,mean_temperature\n";
        series << "0.001,recoat,294\n";  // not a thermal stage: left out
        for (int sample = 0; sample < 3; ++sample) {
          series << fmt::format("{},laser,{}\n", 0.002 + 0.001 * sample,
                                1000 * id + 100 * replicate + sample);
        }
      }
    }
    files_.results = dmls::csv::CsvFile::parse(results, "results.csv");
  }
  void TearDown() override { fs::remove_all(files_.directory); }

  CampaignFiles files_;
};

TEST_F(ReplicatedStore, RunsAreNamedAsTheStoreNamesTheirDirectories) {
  EXPECT_EQ(dmls::reports::record_name(7, 1), "000007");
  EXPECT_EQ(dmls::reports::record_name(7, 3), "000007-r3");
  EXPECT_EQ(files_.run_label(0), "point 1");
  EXPECT_EQ(files_.run_label(1), "point 1 replicate 2");
  EXPECT_EQ(files_.replicates(), 2);
}

TEST_F(ReplicatedStore, EveryRunIsOneLineOfItsOwnReadFromItsOwnDirectory) {
  const dmls::reports::Plot plot = dmls::reports::point_temperatures_plot(files_, {{2, "best"}});
  ASSERT_EQ(plot.data.size(), 1u);
  const std::string& text = plot.data[0].text;
  // Each run's three thermal samples once, in a block of its own (a blank line after it).
  std::map<std::pair<int, int>, int> samples;
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "point,replicate,time_ms,mean_temperature_K");
  int blocks = 0;
  std::pair<int, int> block_run{0, 0};
  while (std::getline(lines, line)) {
    if (line.empty()) {
      ++blocks;
      block_run = {0, 0};
      continue;
    }
    int id = 0, replicate = 0;
    double time = 0.0, temperature = 0.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%lf,%lf", &id, &replicate, &time, &temperature), 4)
        << line;
    if (block_run.first != 0) {
      EXPECT_EQ(block_run, std::make_pair(id, replicate)) << line;
    }
    block_run = {id, replicate};
    const int sample = samples[{id, replicate}]++;
    EXPECT_DOUBLE_EQ(temperature, 1000 * id + 100 * replicate + sample) << line;
  }
  EXPECT_EQ(blocks, 4);
  EXPECT_EQ(samples.size(), 4u);
  for (const auto& [run, count] : samples) EXPECT_EQ(count, 3) << run.first << "-" << run.second;
  // The grey lines of every other run in one clause, the chosen point's runs in another: the
  // file is read twice, not once per run.
  EXPECT_EQ(occurrences(plot.commands, "\"point_temperatures.csv\""), 2u) << plot.commands;
  EXPECT_NE(plot.commands.find("(column(\"point\") == 2) ? NaN"), std::string::npos)
      << plot.commands;
}

TEST_F(ReplicatedStore, APointOfSeveralReplicateRunsIsChosenOnceForEachReason) {
  // Point 2 is the verification, run on both replicate beds, and the best single run; point 1
  // holds the worst.
  files_.results = dmls::csv::CsvFile::parse(
      "id,replicate,kind,status,objective\n1,1,design,done,0.5\n1,2,design,done,0.1\n"
      "2,1,verification,done,0.9\n2,2,verification,done,0.8\n",
      "results.csv");
  files_.responses = {"objective"};
  files_.intent.objective = "objective";
  files_.intent.maximize = true;
  const std::vector<dmls::reports::ChosenPoint> chosen = dmls::reports::chosen_points(files_);
  ASSERT_EQ(chosen.size(), 3u);
  EXPECT_EQ(chosen[0].id, 2);
  EXPECT_EQ(chosen[0].label, "best objective");
  EXPECT_EQ(chosen[1].id, 1);
  EXPECT_EQ(chosen[1].label, "worst objective");
  EXPECT_EQ(chosen[2].id, 2);
  EXPECT_EQ(chosen[2].label, "verification");
}

}  // namespace
