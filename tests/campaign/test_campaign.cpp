// Campaigns run end to end through the executable: the design and its derived columns, bed
// re-use, failed points, resuming after a killed run, and the agreement of the CSV and HDF5
// stores. The campaign is tiny (a 0.3 x 0.3 mm bed of 60 um powder) so that a run takes seconds.

#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "campaign/tiny_campaign.hpp"
#include "engine/io/snapshot_hdf5.hpp"
#include "support/executable.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::testing::column;
using dmls::testing::csv;
using dmls::testing::run_dmls;
using dmls::testing::tiny_campaign;

class Campaign : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / (std::string("dmls_campaign_") + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& text) const {
    const fs::path file = folder_ / "tiny.toml";
    std::ofstream(file) << text;
    return file;
  }
  dmls::testing::Outcome run(const std::string& arguments) const {
    return run_dmls("--threads 2 " + arguments + " -o " + (folder_ / "out").string(), folder_);
  }
  fs::path out() const { return folder_ / "out"; }

  /// Runs the campaign `file` and sends it `signal` once `finished` records are written, while
  /// others run; then resumes it and checks that no record finished before the signal was
  /// written again and that all `total` records are done. SIGKILL ends it at once; SIGINT and
  /// SIGTERM must let it stop by itself, with 128 + the signal and a line on what was kept.
  void kill_and_resume(const fs::path& file, std::size_t finished, std::size_t total,
                       int signal = SIGKILL) const {
    const fs::path err = folder_ / "killed.err";
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const int descriptor = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(descriptor, STDERR_FILENO);
      const std::string output = (out()).string();
      execl(DMLS_EXECUTABLE, DMLS_EXECUTABLE, "--quiet", "--threads", "2", file.c_str(), "-o",
            output.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
    std::size_t written = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      written = 0;
      if (fs::exists(out() / "points")) {
        for (const auto& entry : fs::directory_iterator(out() / "points")) {
          written += fs::exists(entry.path() / "result.json");
        }
      }
      if (written >= finished) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(child, signal);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_GE(written, finished) << "the campaign did not get far enough to be killed mid-way";
    if (signal != SIGKILL) {
      ASSERT_TRUE(WIFEXITED(status)) << "the campaign did not stop by itself";
      EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
      const std::string said = dmls::testing::slurp(err);
      EXPECT_NE(said.find("simulations are kept in " + out().string() +
                          "; run the same command to resume"),
                std::string::npos)
          << said;
    }
    std::map<std::string, fs::file_time_type> before;
    for (const auto& entry : fs::directory_iterator(out() / "points")) {
      if (fs::exists(entry.path() / "result.json")) {
        before[entry.path().filename()] = fs::last_write_time(entry.path() / "result.json");
      }
    }
    ASSERT_LT(before.size(), total) << "every record finished before the kill";
    const dmls::testing::Outcome resumed = run(file.string());
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    for (const auto& [name, time] : before) {
      EXPECT_EQ(fs::last_write_time(out() / "points" / name / "result.json"), time)
          << name << " was recomputed";
    }
    const auto results = csv(out() / "results.csv");
    ASSERT_EQ(results.size(), total + 1);
    for (std::size_t i = 1; i < results.size(); ++i) {
      EXPECT_EQ(results[i][column(results[0], "status")], "done");
    }
    EXPECT_NE(resumed.err.find(std::to_string(before.size()) + " finished before"),
              std::string::npos)
        << resumed.err;
  }

  fs::path folder_;
};

TEST_F(Campaign, RunsEveryPointOnOneSharedBedAndWritesConsistentTables) {
  const dmls::testing::Outcome result = run(write(tiny_campaign(4)).string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::size_t beds = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out() / "beds")) ++beds;
  EXPECT_EQ(beds, 1u) << "power and speed do not change the bed";
  const auto design = csv(out() / "design.csv");
  const auto results = csv(out() / "results.csv");
  ASSERT_EQ(design.size(), 5u);
  ASSERT_EQ(results.size(), 5u);
  const auto& header = design[0];
  for (std::size_t i = 1; i < design.size(); ++i) {
    const double p = std::stod(design[i][column(header, "laser.power")]);
    const double v = std::stod(design[i][column(header, "laser.speed")]);
    // E = P / (v h t) with h = 0.06 mm and t = 0.12 mm.
    EXPECT_NEAR(std::stod(design[i][column(header, "energy_density")]), p / (v * 0.06e-3 * 0.12e-3),
                1e-6 * p / (v * 0.06e-3 * 0.12e-3));
    EXPECT_EQ(results[i][column(results[0], "status")], "done");
    EXPECT_EQ(results[i][column(results[0], "laser.power")],
              design[i][column(header, "laser.power")]);
    const double peak = std::stod(results[i][column(results[0], "peak_mean_temperature")]);
    EXPECT_GT(peak, 294.16);
  }
  EXPECT_TRUE(fs::exists(out() / "campaign.h5"));
  // Without an objective the report compares the few points with each other, each named by its
  // factor values.
  const std::string curves = dmls::testing::slurp(out() / "plots" / "point_temperatures.gp");
  for (std::size_t i = 1; i < design.size(); ++i) {
    EXPECT_NE(curves.find(fmt::format("\"point {} (laser.power = ", i)), std::string::npos)
        << curves;
  }
  const std::string h5 = (out() / "campaign.h5").string();
  const std::string listing = (folder_ / "h5.txt").string();
  ASSERT_EQ(std::system(("h5dump -m %.17g -d /points/000002/responses/peak_mean_temperature " + h5 +
                         " > " + listing)
                            .c_str()),
            0);
  // h5dump shows the stored value; it must be the one in results.csv.
  const std::string text = dmls::testing::slurp(listing);
  const std::size_t at = text.find("(0): ");
  ASSERT_NE(at, std::string::npos) << text;
  const double stored = std::stod(results[2][column(results[0], "peak_mean_temperature")]);
  EXPECT_NEAR(std::stod(text.substr(at + 5)), stored, 1e-9 * stored);
}

TEST_F(Campaign, FailedPointsAreRecordedAndTheCampaignGoesOn) {
  // A spot wider than the 0.3 mm bed is refused by the process: those points fail.
  const std::string spot = R"(
[[design.factor]]
key = "laser.spot_diameter"
min = "100 um"
max = "500 um"
)";
  const dmls::testing::Outcome result = run(write(tiny_campaign(6, spot)).string());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  const auto results = csv(out() / "results.csv");
  int failed = 0, done = 0;
  for (std::size_t i = 1; i < results.size(); ++i) {
    const double spot_diameter = std::stod(results[i][column(results[0], "laser.spot_diameter")]);
    const std::string& status = results[i][column(results[0], "status")];
    EXPECT_EQ(status, spot_diameter > 0.3e-3 ? "failed" : "done") << spot_diameter;
    failed += status == "failed";
    done += status == "done";
  }
  EXPECT_GT(failed, 0);
  EXPECT_GT(done, 0);
  EXPECT_NE(result.err.find("failed"), std::string::npos);
  // Said before anything runs, at the factor's line.
  EXPECT_NE(result.err.find("laser.spot_diameter: at "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("cannot run and will be recorded as failed"), std::string::npos);
}

TEST_F(Campaign, ABedThatCannotBeMadeFailsItsRunsAndIsSaidOnce) {
  // A 50 um layer: the recoat sweeps every particle off, so the one bed of the campaign cannot
  // be made and every point fails the same way. Said once, at the bed; every run is recorded.
  const std::string text = dmls::testing::without_a_bed(tiny_campaign(4));
  const dmls::testing::Outcome result = run(write(text).string());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  const std::string said = "layer 1 recoat: the blade swept every particle off the bed";
  const std::size_t first = result.err.find(said);
  ASSERT_NE(first, std::string::npos) << result.err;
  EXPECT_EQ(result.err.find(said, first + 1), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("its 4 runs are recorded as failed: point 1, point 2, point 3, "
                            "point 4"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("point 1 failed"), std::string::npos) << result.err;
  const auto results = csv(out() / "results.csv");
  ASSERT_EQ(results.size(), 5u);
  for (std::size_t i = 1; i < results.size(); ++i) {
    EXPECT_EQ(results[i][column(results[0], "status")], "failed");
  }
  // The bed is not stored, so a rerun tries it again rather than reusing a failure.
  const dmls::testing::Outcome again = run(write(text).string());
  EXPECT_EQ(again.exit_code, 1) << again.err;
  EXPECT_NE(again.err.find(said), std::string::npos) << again.err;
}

TEST_F(Campaign, ABedFailingAtSomeFactorValuesFailsOnlyThePointsOnIt) {
  // The layer thickness makes the bed: beds under about 60 um lose their powder to the blade
  // while running (no check foresees it); their points fail and the others run.
  const std::string layer = R"(
[[design.factor]]
key = "bed.layer_thickness"
min = "30 um"
max = "110 um"
)";
  const dmls::testing::Outcome result =
      run(write(dmls::testing::on_powder_a_thin_layer_loses(tiny_campaign(4, layer))).string());
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("could not be made"), std::string::npos) << result.err;
  const auto results = csv(out() / "results.csv");
  ASSERT_EQ(results.size(), 5u);
  int failed = 0, done = 0;
  for (std::size_t i = 1; i < results.size(); ++i) {
    const double thickness = std::stod(results[i][column(results[0], "bed.layer_thickness")]);
    const std::string& status = results[i][column(results[0], "status")];
    if (thickness < 55e-6) {
      EXPECT_EQ(status, "failed") << thickness;
    } else if (thickness > 65e-6) {
      EXPECT_EQ(status, "done") << thickness;
    }
    failed += status == "failed";
    done += status == "done";
  }
  EXPECT_GT(failed, 0);
  EXPECT_GT(done, 0);
}

TEST_F(Campaign, ResumesAfterAKilledRunWithoutRedoingFinishedPoints) {
  kill_and_resume(write(tiny_campaign(10, "", "20 ms")), 3, 10);
}

TEST_F(Campaign, RefusesADirectoryOfAnotherCampaignOrChangedInputs) {
  ASSERT_EQ(run(write(tiny_campaign(2)).string()).exit_code, 0);
  std::string changed = tiny_campaign(2);
  changed.replace(changed.find("hatch = \"0.06 mm\""), 17, "hatch = \"0.07 mm\"");
  const dmls::testing::Outcome refused = run(write(changed).string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--restart"), std::string::npos) << refused.err;
  EXPECT_EQ(run(write(changed).string() + " --restart").exit_code, 0);
}

TEST_F(Campaign, MoreSamplesKeepTheFinishedPoints) {
  ASSERT_EQ(run(write(tiny_campaign(3)).string()).exit_code, 0);
  const auto first = csv(out() / "results.csv");
  const dmls::testing::Outcome extended = run(write(tiny_campaign(5)).string());
  ASSERT_EQ(extended.exit_code, 0) << extended.err;
  const auto second = csv(out() / "results.csv");
  ASSERT_EQ(second.size(), 6u);
  for (std::size_t i = 1; i < first.size(); ++i) EXPECT_EQ(first[i], second[i]);
  EXPECT_NE(extended.err.find("3 finished before"), std::string::npos) << extended.err;
}

/// The tiny campaign with `replicates` replicate beds.
std::string replicated(std::string campaign, int replicates) {
  const std::string seed = "seed = 3\n";
  return campaign.replace(campaign.find(seed), seed.size(),
                          seed + "replicates = " + std::to_string(replicates) + "\n");
}

TEST_F(Campaign, ReplicatesRunEveryPointOnEachReplicateBedAndSummariseThem) {
  const dmls::testing::Outcome result = run(write(replicated(tiny_campaign(3), 2)).string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::size_t beds = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out() / "beds")) ++beds;
  EXPECT_EQ(beds, 2u) << "one bed per replicate";
  EXPECT_TRUE(fs::exists(out() / "points" / "000003-r2" / "result.json"));
  const auto results = csv(out() / "results.csv");
  ASSERT_EQ(results.size(), 7u) << "one row per point and replicate";
  const std::size_t replicate = column(results[0], "replicate");
  const std::size_t mean = column(results[0], "final_mean_temperature");
  ASSERT_LT(replicate, results[0].size());
  const auto points = csv(out() / "points.csv");
  ASSERT_EQ(points.size(), 4u);
  const std::size_t n = column(points[0], "n");
  const std::size_t point_mean = column(points[0], "final_mean_temperature_mean");
  const std::size_t point_sd = column(points[0], "final_mean_temperature_sd");
  bool beds_differ = false;
  for (std::size_t p = 1; p <= 3; ++p) {
    const std::vector<std::string>& first = results[2 * p - 1];
    const std::vector<std::string>& second = results[2 * p];
    EXPECT_EQ(first[replicate], "1");
    EXPECT_EQ(second[replicate], "2");
    const double a = std::stod(first[mean]);
    const double b = std::stod(second[mean]);
    beds_differ = beds_differ || a != b;
    EXPECT_EQ(points[p][n], "2");
    EXPECT_NEAR(std::stod(points[p][point_mean]), (a + b) / 2, 1e-9 * std::abs(a));
    EXPECT_NEAR(std::stod(points[p][point_sd]), std::abs(a - b) / std::sqrt(2.0),
                1e-9 * std::abs(a) + 1e-12);
  }
  EXPECT_TRUE(beds_differ) << "the replicates ran on different beds";
}

TEST_F(Campaign, CtrlCAndSigtermStopAtTheNextSafePointAndTheRunResumes) {
  kill_and_resume(write(tiny_campaign(10, "", "20 ms")), 3, 10, SIGINT);
  fs::remove_all(out());
  kill_and_resume(write(tiny_campaign(10, "", "20 ms")), 3, 10, SIGTERM);
}

TEST_F(Campaign, AReplicatedCampaignResumedAfterAKillLosesNoRecord) {
  kill_and_resume(write(replicated(tiny_campaign(4, "", "20 ms"), 3)), 4, 12);
}

TEST_F(Campaign, TooFewScanLinesAreAWarningAtTheHatchFactorsLine) {
  // The tiny bed's scan rectangle is 0.24 x 0.18 mm: a hatch of 0.1 mm gives 1 line along x.
  const std::string factor =
      "\n[[design.factor]]\nkey = \"laser.hatch\"\nmin = \"0.03 mm\"\nmax = \"0.1 mm\"\n";
  const std::string text = tiny_campaign(4, factor);
  const fs::path file = write(text);
  const dmls::testing::Outcome checked = run_dmls("check " + file.string(), folder_);
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  // The line of the factor's max, counted in the file.
  const std::size_t at = text.find("max = \"0.1 mm\"");
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  const std::string expected = fmt::format("tiny.toml:{}:7: warning: design.factor[3].max:", line);
  EXPECT_NE(checked.out.find(expected), std::string::npos) << checked.out;
  EXPECT_NE(checked.out.find("fewer than 3 for laser.hatch from 0.06 to 0.1 mm"), std::string::npos)
      << checked.out;
  const dmls::testing::Outcome dry = run(file.string() + " --dry-run");
  EXPECT_NE(dry.out.find(expected), std::string::npos) << dry.out;
  // A hatch range that keeps three lines everywhere is not warned about.
  const std::string fine =
      "\n[[design.factor]]\nkey = \"laser.hatch\"\nmin = \"0.03 mm\"\nmax = \"0.06 mm\"\n";
  const dmls::testing::Outcome quiet =
      run_dmls("check " + write(tiny_campaign(4, fine)).string(), folder_);
  EXPECT_EQ(quiet.out.find("fewer than"), std::string::npos) << quiet.out;
}

TEST_F(Campaign, QuietPrintsOnlyWarningsAndTheLogKeepsEverything) {
  const dmls::testing::Outcome quiet = run("--quiet " + write(tiny_campaign(2)).string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("info:"), std::string::npos) << quiet.err;
  const std::string log = dmls::testing::slurp(out() / "campaign.log");
  EXPECT_NE(log.find("info: campaign 'tiny'"), std::string::npos) << log;
  EXPECT_NE(log.find("debug:"), std::string::npos) << log;
}

TEST_F(Campaign, DesignSizeAndStoreNameAreBoundedAtTheirLines) {
  const auto refused = [&](const std::string& text, const std::string& expected) {
    const dmls::testing::Outcome result = run(write(text).string());
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(out())) << "nothing is written for a refused campaign";
  };
  std::string wrapped = tiny_campaign(4);
  // 2^32 + 2 became 2 points through a 32-bit cast.
  wrapped.replace(wrapped.find("samples = 4"), 11, "samples = 4294967298");
  refused(wrapped,
          "tiny.toml:36:11: error: design.samples: 4294967298 is outside the allowed "
          "range [1, 100000]");
  std::string escaping = tiny_campaign(4);
  escaping.replace(escaping.find("name = \"tiny\""), 13, "name = \"../../escape\"");
  refused(escaping, "tiny.toml:2:8: error: campaign.name: '../../escape' is not a plain folder");
  std::string factorial = tiny_campaign(4);
  factorial.replace(factorial.find("method = \"lhs\""), 14, "method = \"factorial\"\nlevels = 400");
  refused(factorial, "error: design.levels: 400 levels of 2 factors make 1.6e+05 points");
  // The design methods judge their own sizes (design::DesignMethod); a listed design its file.
  std::string listed = tiny_campaign(4);
  listed.replace(listed.find("method = \"lhs\""), 14, "method = \"list\"");
  refused(listed, "error: design.method: 'list' needs design.points (a CSV file of points)");
  // A point whose run would be refused (here: its snapshots would fill a disk) refuses the
  // campaign before its store exists, at the key's line, naming the point.
  const std::string flooding = tiny_campaign(4) + "\n[output]\nsnapshot_interval = \"1e-12 s\"\n";
  refused(flooding, "error: output.snapshot_interval: at every design point (the first: ");
  // A factor range in which every point's spot is wider than the bed is refused at the factor's
  // entry.
  const std::string wide = tiny_campaign(
      4, "\n[[design.factor]]\nkey = \"laser.spot_diameter\"\nmin = \"0.4 mm\"\nmax = \"1 mm\"\n");
  refused(wide, "tiny.toml:49:7: error: laser.spot_diameter: at every design point (the first: ");
  refused(wide, "is larger than the bed");
  // A factor that makes the bed, unstable at some of its values (here: the time step): those
  // points' beds cannot be made, said at the factor's line before anything runs; the campaign is
  // not refused, and those points are recorded as failed when they run.
  const std::string unstable = tiny_campaign(
      4, "\n[[design.factor]]\nkey = \"time.step\"\nmin = \"1e-8 s\"\nmax = \"2e-5 s\"\n");
  const dmls::testing::Outcome dry = run(write(unstable).string() + " --dry-run");
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.out.find("tiny.toml:49:7: warning: time.step: at "), std::string::npos) << dry.out;
  EXPECT_NE(dry.out.find("cannot run and will be recorded as failed"), std::string::npos)
      << dry.out;
}

TEST_F(Campaign, AnInputInAnotherFolderFindsTheFilesItNames) {
  // The paths of an input are relative to its own folder, resolved once: run from the parent
  // folder as sub/list.toml, design.points = "points.csv" is sub/points.csv (it was read as
  // sub/sub/points.csv).
  fs::create_directories(folder_ / "sub");
  std::ofstream(folder_ / "sub" / "points.csv") << "laser.power,laser.speed\n150,0.9\n250,0.85\n";
  std::string text = tiny_campaign(4);
  text.replace(text.find("method = \"lhs\""), 14, "method = \"list\"\npoints = \"points.csv\"");
  std::ofstream(folder_ / "sub" / "list.toml") << text;
  const dmls::testing::Outcome dry = dmls::testing::run_command(
      "cd " + folder_.string() + " && " + DMLS_EXECUTABLE + " sub/list.toml --dry-run", folder_);
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.out.find("list design, 2 points"), std::string::npos) << dry.out;
}

TEST_F(Campaign, AnInterruptedBedIsPouredAgain) {
  const fs::path file = write(tiny_campaign(2));
  ASSERT_EQ(run(file.string()).exit_code, 0);
  // What a kill during the pour leaves: no marker, no bed.h5, a truncated snapshot file; and
  // points that have yet to run.
  const fs::path bed = fs::directory_iterator(out() / "beds")->path();
  fs::remove(bed / "position.json");
  fs::remove(bed / "bed.h5");
  ASSERT_TRUE(fs::exists(bed / "snapshots.h5"));
  fs::resize_file(bed / "snapshots.h5", 100);
  fs::remove_all(out() / "points");
  const dmls::testing::Outcome again = run(file.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(fs::exists(bed / "position.json"));
  EXPECT_EQ(csv(out() / "results.csv").size(), 3u);
}

TEST_F(Campaign, ASimulationRunAgainReplacesItsSnapshots) {
  std::string text = tiny_campaign(2);
  text = text.substr(text.find("[material]"));
  text = text.substr(0, text.find("[design]"));
  const fs::path file = write(text);
  const fs::path directory = folder_ / "sim";
  const std::string command = "simulate " + file.string() + " -o " + directory.string();
  ASSERT_EQ(run_dmls(command, folder_).exit_code, 0);
  const std::size_t first = dmls::engine::list_snapshots(directory / "snapshots.h5").size();
  ASSERT_EQ(run_dmls(command, folder_).exit_code, 0);
  EXPECT_EQ(dmls::engine::list_snapshots(directory / "snapshots.h5").size(), first)
      << "the second run appended to the first one's snapshots";
}

TEST_F(Campaign, AFullDiskEndsTheRunWithOneLineAndTheStoreResumes) {
  // results.csv's temporary file on a full device (/dev/full: every write fails with ENOSPC),
  // in a directory that already holds the campaign's log.
  fs::create_directories(out());
  std::ofstream(out() / "campaign.log").flush();
  fs::create_symlink("/dev/full", out() / "results.csv.tmp");
  const fs::path file = write(tiny_campaign(3));
  const dmls::testing::Outcome full = run(file.string());
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("error: cannot write " + (out() / "results.csv.tmp").string() +
                          ": No space left on device"),
            std::string::npos)
      << full.err;
  EXPECT_EQ(full.err.find("terminate"), std::string::npos) << full.err;
  fs::remove(out() / "results.csv.tmp");  // space is back
  const dmls::testing::Outcome resumed = run(file.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(csv(out() / "results.csv").size(), 4u);
}

TEST_F(Campaign, DryRunDescribesAndRunsNothing) {
  const dmls::testing::Outcome dry = run(write(tiny_campaign(4)).string() + " --dry-run");
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.out.find("4 points"), std::string::npos) << dry.out;
  // The bed's cost from a probe of this machine, the points' not measured yet, and the total.
  EXPECT_NE(dry.out.find("estimated cost on 2 thread(s): at least "), std::string::npos) << dry.out;
  EXPECT_NE(dry.out.find("1 bed(s), about "), std::string::npos) << dry.out;
  EXPECT_NE(dry.out.find("particle-steps/s, measured now by a "), std::string::npos) << dry.out;
  EXPECT_NE(dry.out.find("4 simulation(s) of the design to run: not measured"), std::string::npos)
      << dry.out;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(Campaign, ADryRunAfterARunCountsWhatIsLeftAtTheRateOfThePointsRun) {
  ASSERT_EQ(run(write(tiny_campaign(2)).string()).exit_code, 0);
  // Two more samples: the bed is stored, two points are done, two are left.
  const dmls::testing::Outcome dry = run(write(tiny_campaign(4)).string() + " --dry-run");
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_EQ(dry.out.find("bed(s), about"), std::string::npos) << "the stored bed is not made again";
  EXPECT_NE(dry.out.find("estimated cost on 2 thread(s): "), std::string::npos) << dry.out;
  EXPECT_EQ(dry.out.find("at least"), std::string::npos) << dry.out;
  EXPECT_NE(dry.out.find("2 simulation(s) of the design to run, about "), std::string::npos)
      << dry.out;
  EXPECT_NE(dry.out.find("(the median of the points already in "), std::string::npos) << dry.out;
  // The run logs the estimate beside what the bed took.
  EXPECT_NE(dmls::testing::slurp(out() / "campaign.log").find(" against "), std::string::npos);
}

}  // namespace

// --- the analysis: surrogates, optimum, verification, sensitivity, predict ------------------

namespace {

const std::string kOptimize = R"(
[surrogate]
model = "kriging"

[optimize]
objective = "temperature_cv"
sense = "minimize"
rounds = 1
# The round must add its point however little the model expects to gain (on some beds the
# optimum is on a bound and the expected improvement is tiny).
improvement_tolerance = 0
trade_off = "build_rate"
front_points = 5

[[optimize.variable]]
key = "laser.speed"

[[optimize.fixed]]
key = "laser.power"
value = "200 W"

[[optimize.constraint]]
response = "energy_density"
max = "150 J/mm^3"
)";

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

/// The first number after `label` in `text`.
double number_after(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  EXPECT_NE(at, std::string::npos) << label << " not in\n" << text;
  return at == std::string::npos ? NAN : std::stod(text.substr(at + label.size()));
}

}  // namespace

TEST_F(Campaign, AVerificationPointThatCannotRunIsRecordedAsFailedNotRun) {
  // The optimum is asked at a spot of 315 um, inside the design's range but wider than the
  // 0.3 mm bed: the verification point is checked as a design point is, recorded as failed with
  // the reason and not run; the campaign ends with its answer.
  std::string text = tiny_campaign(6, R"(
[[design.factor]]
key = "laser.spot_diameter"
min = "100 um"
max = "320 um"
)") + kOptimize;
  text.replace(text.find("rounds = 1"), 10, "rounds = 0");
  text += "\n[[optimize.fixed]]\nkey = \"laser.spot_diameter\"\nvalue = \"315 um\"\n";
  const dmls::testing::Outcome result = run(write(text).string());
  const auto results = csv(out() / "results.csv");
  ASSERT_GE(results.size(), 2u) << result.err;
  const auto& last = results.back();
  EXPECT_EQ(last[column(results[0], "kind")], "verification") << result.err;
  EXPECT_EQ(last[column(results[0], "status")], "failed");
  EXPECT_NE(result.err.find("cannot run and is recorded as failed: laser.spot_diameter: "),
            std::string::npos)
      << result.err;
  // Never run: its folder holds its record alone.
  const fs::path folder =
      out() / "points" / fmt::format("{:06d}", std::stoi(last[column(results[0], "id")]));
  ASSERT_TRUE(fs::exists(folder / "result.json"));
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  EXPECT_TRUE(fs::exists(out() / "optimum.json"));
}

TEST_F(Campaign, FitsOptimisesVerifiesAndResumesWithoutRunningAgain) {
  const fs::path file = write(tiny_campaign(5) + kOptimize);
  const dmls::testing::Outcome first = run(file.string());
  ASSERT_EQ(first.exit_code, 0) << first.err;

  // Five design points, one refinement point, one verification point, all in results.csv.
  const auto results = csv(out() / "results.csv");
  ASSERT_EQ(results.size(), 8u);
  const auto& header = results[0];
  EXPECT_EQ(results[6][column(header, "kind")], "refinement");
  EXPECT_EQ(results[7][column(header, "kind")], "verification");
  EXPECT_EQ(results[7][column(header, "status")], "done");

  // The Rosenthal field's cap is every point's peak particle temperature: listed as constant,
  // not fitted and drawn as a surface.
  bool listed = false;
  const nlohmann::json surrogates = read_json(out() / "surrogate.json");
  for (const auto& skipped : surrogates["skipped"]) {
    if (skipped["name"] != "peak_particle_temperature") continue;
    listed =
        skipped["reason"].get<std::string>().rfind("constant: every point gives 1713.15 K", 0) == 0;
  }
  EXPECT_TRUE(listed) << surrogates["skipped"].dump();
  EXPECT_FALSE(fs::exists(out() / "plots" / "surrogate_map_peak_particle_temperature.png"));

  const nlohmann::json optimum = read_json(out() / "optimum.json");
  const double power = optimum["point"]["laser.power"];
  const double speed = optimum["point"]["laser.speed"];
  EXPECT_EQ(power, 200.0) << "the fixed factor keeps its value";
  EXPECT_EQ(std::stod(results[7][column(header, "laser.speed")]), speed);
  // The energy-density constraint, recomputed here: E = P / (v h t), h = 0.06 mm, t = 0.12 mm.
  const double energy = power / (speed * 0.06e-3 * 0.12e-3);
  const nlohmann::json& constraint = optimum["constraints"][0];
  EXPECT_NEAR(constraint["value"].get<double>(), energy, 1e-9 * energy);
  EXPECT_EQ(constraint["satisfied"].get<bool>(), energy <= 150e9 * (1 + 1e-6));
  EXPECT_EQ(constraint["active"].get<bool>(), std::abs(energy - 150e9) <= 1e-6 * 150e9);
  const nlohmann::json& verified = optimum["verification"]["comparison"]["temperature_cv"];
  EXPECT_EQ(verified["simulated"].get<double>(),
            std::stod(results[7][column(header, "temperature_cv")]));
  // The optimum's interval covers the free factor only, within its bounds, and is on the screen
  // in the factor's display unit.
  const nlohmann::json& interval = optimum["interval"]["variables"];
  ASSERT_TRUE(interval.contains("laser.speed")) << optimum.dump(1);
  EXPECT_FALSE(interval.contains("laser.power")) << "a fixed factor has no interval";
  const double low = interval["laser.speed"]["low"];
  const double high = interval["laser.speed"]["high"];
  EXPECT_LE(0.8, low);
  EXPECT_LE(low, high);
  EXPECT_LE(high, 1.0);
  EXPECT_NE(first.err.find("laser.speed = "), std::string::npos) << first.err;
  EXPECT_NE(first.err.find(" mm/s (95 % interval "), std::string::npos) << first.err;
  // The run ends with the answer, in the factors' input units and the constraint's words.
  EXPECT_NE(first.out.find("The answer ("), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("laser.power = 200 W (fixed)"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("limits: energy_density at most 150 J/mm³ ("), std::string::npos)
      << first.out;
  EXPECT_EQ(constraint["unit"], "J/m^3");

  // predict rebuilds the model from surrogate.json alone; at the optimum (its default) it must
  // give the optimiser's objective.
  const dmls::testing::Outcome predicted =
      run_dmls("predict " + out().string() + " --response temperature_cv", folder_);
  ASSERT_EQ(predicted.exit_code, 0) << predicted.err;
  EXPECT_NE(predicted.out.find("(optimum)"), std::string::npos) << predicted.out;
  const double objective = optimum["objective"];
  EXPECT_NEAR(number_after(predicted.out, "\ntemperature_cv"), objective,
              1e-5 * std::abs(objective));

  // The trade-off against build rate v h (h = 0.06 mm) along the one free factor: the front runs
  // from the optimum (the same point: no limit is on build rate) to faster settings, every point
  // meets the energy-density limit the front keeps, and the temperature CV pays for the speed.
  const auto front = csv(out() / "analysis" / "pareto.csv");
  if (speed >= 1.0 - 1e-6) {
    EXPECT_EQ(front.size(), 2u) << "at the fastest setting the front is the optimum alone";
  } else {
    ASSERT_GE(front.size(), 3u) << "a front of at least two points";
  }
  const auto& columns = front[0];
  for (std::size_t r = 1; r < front.size(); ++r) {
    const double v = std::stod(front[r][column(columns, "laser.speed")]);
    const double rate = std::stod(front[r][column(columns, "build_rate")]);
    EXPECT_NEAR(rate, v * 0.06e-3, 1e-9 * rate) << "the exact formula, row " << r;
    EXPECT_LE(200.0 / (v * 0.06e-3 * 0.12e-3), 150e9 * (1 + 1e-5)) << "row " << r;
    if (r == 1) continue;
    EXPECT_GT(rate, std::stod(front[r - 1][column(columns, "build_rate")])) << "row " << r;
    EXPECT_GE(std::stod(front[r][column(columns, "temperature_cv")]),
              std::stod(front[r - 1][column(columns, "temperature_cv")]))
        << "a front point better in both goals than its neighbour, row " << r;
  }
  EXPECT_NEAR(std::stod(front[1][column(columns, "temperature_cv")]),
              optimum["objective"].get<double>(), 1e-6);
  EXPECT_EQ(optimum["trade_off"]["response"], "build_rate");
  EXPECT_NEAR(optimum["trade_off"]["at_optimum"].get<double>(), speed * 0.06e-3, 1e-12);
  EXPECT_NE(first.out.find("trade-off: along the front of "), std::string::npos) << first.out;
  EXPECT_TRUE(fs::exists(out() / "tables" / "pareto.csv"));
  EXPECT_TRUE(fs::exists(out() / "plots" / "trade_off.png"));

  // One sensitivity row per fitted response and factor, in the analysis folder, not the root.
  const auto sensitivity = csv(out() / "analysis" / "sensitivity.csv");
  EXPECT_EQ(sensitivity.size(), 1 + 2 * surrogates["responses"].size());
  EXPECT_TRUE(fs::exists(out() / "analysis" / "main_effects.csv"));
  EXPECT_FALSE(fs::exists(out() / "sensitivity.csv"));
  const std::string listing = (folder_ / "h5.txt").string();
  ASSERT_EQ(std::system(("h5dump -m %.17g -d /optimum/point/laser.speed " +
                         (out() / "campaign.h5").string() + " > " + listing)
                            .c_str()),
            0);
  EXPECT_EQ(number_after(dmls::testing::slurp(listing), "(0): "), speed);
  // The surrogate's tables are in campaign.h5 too: the first leave-one-out prediction there is
  // the one of loo_temperature_cv.csv.
  ASSERT_EQ(std::system(("h5dump -m %.17g -d /surrogate/temperature_cv/loo/predicted " +
                         (out() / "campaign.h5").string() + " > " + listing)
                            .c_str()),
            0);
  EXPECT_EQ(number_after(dmls::testing::slurp(listing), "(0): "),
            std::stod(csv(out() / "analysis" / "loo_temperature_cv.csv").at(1).at(1)));
  ASSERT_EQ(
      std::system(("h5dump -n " + (out() / "campaign.h5").string() + " > " + listing).c_str()), 0);
  EXPECT_NE(dmls::testing::slurp(listing).find("/surrogate/temperature_cv/slice_laser.power/mean"),
            std::string::npos);

  // A second run of the finished campaign runs nothing and writes the same optimum.
  const auto written = fs::last_write_time(out() / "points" / "000007" / "result.json");
  const dmls::testing::Outcome again = run(file.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("7 finished before, 0 to run"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("running"), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(out() / "points" / "000007" / "result.json"), written);
  EXPECT_EQ(read_json(out() / "optimum.json"), optimum);
}

TEST_F(Campaign, MinimisingASpreadUnderTheRosenthalCapIsAWarning) {
  const std::string text = tiny_campaign(5) + kOptimize;
  const dmls::testing::Outcome checked = run_dmls("check " + write(text).string(), folder_);
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  const std::size_t at = text.find("objective = ");
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  EXPECT_NE(checked.out.find(fmt::format("tiny.toml:{}:13: warning: optimize.objective: "
                                         "minimising temperature_cv with the Rosenthal source "
                                         "rewards saturation",
                                         line)),
            std::string::npos)
      << checked.out;
}

TEST_F(Campaign, TooFewPointsForTheModelAreRefusedBeforeAnythingRuns) {
  std::string text = tiny_campaign(4) + "\n[surrogate]\nmodel = \"quadratic\"\n";
  const dmls::testing::Outcome refused = run(write(text).string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("tiny.toml:"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("surrogate.model"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("needs at least 8 successful points"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(out())) << "a refused campaign wrote its store";
  // A directory that holds something else is refused, and gains no campaign.log.
  fs::create_directories(out());
  std::ofstream(out() / "notes.txt") << "mine\n";
  const dmls::testing::Outcome foreign = run(write(tiny_campaign(4)).string());
  EXPECT_EQ(foreign.exit_code, 2) << foreign.err;
  EXPECT_NE(foreign.err.find("is not empty and holds no campaign"), std::string::npos)
      << foreign.err;
  EXPECT_FALSE(fs::exists(out() / "campaign.log"));
}

TEST_F(Campaign, AFailureRadiusOutsideTheUnitCubeIsRefusedAtItsLine) {
  for (const char* radius : {"0", "1.5"}) {
    const std::string text =
        tiny_campaign(4) +
        "\n[optimize]\nobjective = \"temperature_cv\"\nfailure_radius = " + radius + "\n";
    const dmls::testing::Outcome refused = run_dmls("check " + write(text).string(), folder_);
    EXPECT_EQ(refused.exit_code, 2) << radius;
    EXPECT_NE(refused.err.find("tiny.toml:50:18: error: optimize.failure_radius"),
              std::string::npos)
        << refused.err;
  }
}

TEST_F(Campaign, PredictRefusesAnUnknownFactorAndADirectoryWithoutSurrogates) {
  const dmls::testing::Outcome empty =
      run_dmls("predict " + folder_.string() + " --set laser.hatch=0.1mm", folder_);
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("no surrogate.json"), std::string::npos) << empty.err;
  std::ofstream(folder_ / "surrogate.json")
      << R"({"factors": [{"key": "laser.hatch", "unit": "m", "min": 1e-4, "max": 2e-4,
             "log_scale": false}], "responses": []})";
  const dmls::testing::Outcome unknown =
      run_dmls("predict " + folder_.string() + " --set laser.hatc=0.1mm", folder_);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("'laser.hatc' is not a factor of this campaign (did you mean "
                             "laser.hatch?)"),
            std::string::npos)
      << unknown.err;
}

/// Each mistake in [optimize] is reported at its file, line and key, with exit code 2.
struct OptimizeMistake {
  std::string name;
  std::string section;   ///< appended to the tiny campaign
  std::string expected;  ///< "line:column: error: key: message" (part of it)
};

class OptimizeMistakes : public Campaign, public ::testing::WithParamInterface<OptimizeMistake> {};

TEST_P(OptimizeMistakes, AreReportedAtTheirKeyAndLine) {
  const fs::path file = write(tiny_campaign(4) + GetParam().section);
  const dmls::testing::Outcome checked = run_dmls("check " + file.string(), folder_);
  EXPECT_EQ(checked.exit_code, 2);
  EXPECT_NE(checked.err.find(GetParam().expected), std::string::npos) << checked.err;
  // Run, the campaign is refused the same way before anything is written.
  const dmls::testing::Outcome ran = run(file.string());
  EXPECT_EQ(ran.exit_code, 2) << ran.err;
  EXPECT_NE(ran.err.find(GetParam().expected), std::string::npos) << ran.err;
  EXPECT_FALSE(fs::exists(out())) << "a refused campaign wrote its store";
}

// The tiny campaign has 46 lines; the appended sections start on line 47.
INSTANTIATE_TEST_SUITE_P(
    Campaign, OptimizeMistakes,
    ::testing::Values(
        OptimizeMistake{"ObjectiveNotAResponse", "[optimize]\nobjective = \"temperature_vc\"\n",
                        "tiny.toml:48:13: error: optimize.objective: 'temperature_vc' is not one "
                        "of"},
        OptimizeMistake{"VariableNotAFactor",
                        "[optimize]\nobjective = \"temperature_cv\"\n[[optimize.variable]]\n"
                        "key = \"laser.hatch\"\n",
                        "tiny.toml:50:7: error: optimize.variable[1].key: 'laser.hatch' is not a "
                        "factor of the design; the factors are laser.power, laser.speed"},
        OptimizeMistake{"FixedValueOutsideTheDesign",
                        "[optimize]\nobjective = \"temperature_cv\"\n[[optimize.fixed]]\n"
                        "key = \"laser.power\"\nvalue = \"400 W\"\n",
                        "tiny.toml:51:9: error: optimize.fixed[1].value: 400 lies outside the "
                        "factor's design range [100, 300]"},
        OptimizeMistake{"ConstraintWithoutLimits",
                        "[optimize]\nobjective = \"temperature_cv\"\n[[optimize.constraint]]\n"
                        "response = \"build_rate\"\n",
                        "tiny.toml:50:12: error: optimize.constraint[1].response: a constraint "
                        "needs a min, a max or both"},
        OptimizeMistake{"ConstraintLimitInAWrongUnit",
                        "[optimize]\nobjective = \"temperature_cv\"\n[[optimize.constraint]]\n"
                        "response = \"build_rate\"\nmin = \"3 W\"\n",
                        "tiny.toml:51:7: error: optimize.constraint[1].min:"},
        OptimizeMistake{"UnknownAlgorithm",
                        "[optimize]\nobjective = \"temperature_cv\"\nalgorithm = \"GN_DIRECTX\"\n",
                        "tiny.toml:49:13: error: optimize.algorithm:"},
        OptimizeMistake{"TradeOffWithoutObjective", "[optimize]\ntrade_off = \"build_rate\"\n",
                        "tiny.toml:48:13: error: optimize.trade_off: a trade-off needs an "
                        "objective"},
        OptimizeMistake{"TradeOffIsTheObjective",
                        "[optimize]\nobjective = \"temperature_cv\"\ntrade_off = "
                        "\"temperature_cv\"\n",
                        "tiny.toml:49:13: error: optimize.trade_off: the trade-off is the "
                        "objective itself"},
        OptimizeMistake{"OneFrontPoint",
                        "[optimize]\nobjective = \"temperature_cv\"\ntrade_off = "
                        "\"build_rate\"\nfront_points = 1\n",
                        "tiny.toml:50:16: error: optimize.front_points:"},
        OptimizeMistake{"NoObjective", "[optimize]\nrounds = 2\n",
                        "tiny.toml:48:10: error: optimize.rounds: [optimize] needs an objective"},
        OptimizeMistake{"ThresholdWithoutLimits",
                        "[[campaign.threshold]]\nresponse = \"temperature_cv\"\n",
                        "tiny.toml:48:12: error: campaign.threshold[1].response: a threshold "
                        "needs a min, a max or both"},
        OptimizeMistake{"ThresholdOnAnUnknownResponse",
                        "[[campaign.threshold]]\nresponse = \"temperature\"\nmax = \"1 K\"\n",
                        "tiny.toml:48:12: error: campaign.threshold[1].response: 'temperature' is "
                        "not one of"},
        OptimizeMistake{"SurrogateResponseUnknown",
                        "[surrogate]\nresponses = \"peak, temperature_cv\"\n",
                        "tiny.toml:48:13: error: surrogate.responses: 'peak' is not a response"}),
    [](const ::testing::TestParamInfo<OptimizeMistake>& info) { return info.param.name; });

/// `campaign.responses` and `[[campaign.threshold]]` in the tiny campaign.
std::string with_kept_responses(const std::string& kept, const std::string& appended) {
  std::string text = tiny_campaign(4) + appended;
  const std::string seed = "seed = 3\n";
  text.insert(text.find(seed) + seed.size(), "responses = \"" + kept + "\"\n");
  return text;
}

TEST_F(Campaign, KeepsTheNamedResponsesAndMarksThresholds) {
  const std::string threshold = R"(
[[campaign.threshold]]
response = "peak_mean_temperature"
min = "300 K"
)";
  const dmls::testing::Outcome result =
      run(write(with_kept_responses("temperature_cv, peak_mean_temperature", threshold)).string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto results = csv(out() / "results.csv");
  ASSERT_EQ(results.size(), 5u);
  // Kept responses come in the order of docs/responses.md, whatever the order in the file.
  const std::vector<std::string> expected{"id",
                                          "kind",
                                          "laser.power",
                                          "laser.speed",
                                          "status",
                                          "peak_mean_temperature",
                                          "temperature_cv",
                                          "thresholds",
                                          "error"};
  EXPECT_EQ(results[0], expected);
  for (std::size_t i = 1; i < results.size(); ++i) {
    const double peak = std::stod(results[i][5]);
    EXPECT_EQ(results[i][7], peak >= 300.0 ? "pass"
                                           : fmt::format("miss: peak_mean_temperature "
                                                         "{:.6g} < 300",
                                                         peak));
  }
  const std::string listing = (folder_ / "h5.txt").string();
  ASSERT_EQ(
      std::system(("h5dump -n " + (out() / "campaign.h5").string() + " > " + listing).c_str()), 0);
  const std::string text = dmls::testing::slurp(listing);
  EXPECT_NE(text.find("/points/000001/responses/temperature_cv"), std::string::npos) << text;
  EXPECT_EQ(text.find("/points/000001/responses/temperature_std"), std::string::npos)
      << "a response not kept is left out of campaign.h5";
}

TEST_F(Campaign, WhatIsOptimisedMustBeKept) {
  const dmls::testing::Outcome checked = run_dmls(
      "check " +
          write(with_kept_responses("temperature_cv",
                                    "[optimize]\nobjective = \"peak_particle_temperature\"\n"))
              .string(),
      folder_);
  EXPECT_EQ(checked.exit_code, 2);
  EXPECT_NE(
      checked.err.find("tiny.toml:49:13: error: optimize.objective: 'peak_particle_temperature' "
                       "is not among campaign.responses"),
      std::string::npos)
      << checked.err;
}
