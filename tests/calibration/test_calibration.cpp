// Tests of `dmls-study calibrate` (study/calibration/) through the executable: parameters the
// program itself used are recovered from its own simulations within their posterior intervals,
// a held-out row is predicted within its interval, the verification reproduces the rows, mistakes
// are refused at their line before anything is written, and a calibration killed mid-way resumes
// and comes to the same fit.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "support/executable.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::testing::run_dmls;
using dmls::testing::slurp;

/// The campaign tests' tiny bed (0.36 x 0.3 mm of 60 um powder) under the energy-conserving
/// gaussian beam, whose absorbed energy is proportional to the absorptivity: an identifiable
/// parameter with a known answer.
std::string tiny_input(const std::string& laser_extra) {
  return R"([material]
preset = "15-5PH"

[powder]
diameter = "60 um"

[bed]
length = "0.36 mm"
width = "0.3 mm"
layer_thickness = "0.12 mm"

[laser]
source = "gaussian"
spot_diameter = "120 um"
margin = "0.06 mm"
hatch = "0.06 mm"
)" + laser_extra +
         R"(
[[stage]]
type = "deposit"

[[stage]]
type = "recoat"

[[stage]]
type = "laser"

[[stage]]
type = "hold"
duration = "0.5 ms"
)";
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

class Calibration : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / (std::string("dmls_calibration_") + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = folder_ / name;
    std::ofstream(file) << text;
    return file;
  }
  fs::path out() const { return folder_ / "out"; }

  /// The absorbed energy the program simulates at absorptivity 0.5 and `power`.
  double truth(const std::string& power) const {
    const fs::path file =
        write("truth.toml", tiny_input("absorptivity = 0.5\npower = \"" + power + "\"\n"));
    const auto run = run_dmls(
        "--threads 2 simulate " + file.string() + " -o " + (folder_ / "truth").string(), folder_);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return read_json(folder_ / "truth" / "summary.json").at("energy").at("absorbed");
  }

  /// A calibration of the absorptivity to the absorbed energy at 150 and 250 W (2 % standard
  /// uncertainty), with a held-out row at 200 W.
  std::string absorptivity_calibration(double at150, double at250, double at200) const {
    const auto row = [](const char* power, double value, bool held_out) {
      return fmt_row(power, value, held_out);
    };
    return tiny_input("") + R"(
[calibration]
samples = 6
posterior_samples = 2000

[[calibration.parameter]]
key = "laser.absorptivity"
min = 0.2
max = 0.8
)" + row("150 W", at150, false) +
           row("250 W", at250, false) + row("200 W", at200, true);
  }

  static std::string fmt_row(const char* power, double value, bool held_out) {
    return std::string("\n[[calibration.observation]]\nresponse = \"absorbed_energy\"\n") +
           "at = \"laser.power = " + power + "\"\nvalue = " + std::to_string(value) +
           "\nuncertainty = " + std::to_string(0.02 * value) + "\n" +
           (held_out ? "held_out = true\n" : "");
  }

  fs::path folder_;
};

TEST_F(Calibration, RecoversTheAbsorptivityTheProgramUsedAndPredictsAHeldOutRow) {
  const double at150 = truth("150 W"), at250 = truth("250 W"), at200 = truth("200 W");
  const fs::path file = write("calibrate.toml", absorptivity_calibration(at150, at250, at200));
  const auto run =
      run_dmls("--threads 2 calibrate " + file.string() + " -o " + out().string(), folder_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json record = read_json(out() / "calibration.json");
  const nlohmann::json& p = record.at("parameters").at(0);
  EXPECT_EQ(p.at("key"), "laser.absorptivity");
  const double best = p.at("best_fit");
  EXPECT_NEAR(best, 0.5, 0.02) << record.dump(1);
  const nlohmann::json& interval = p.at("posterior").at("interval_95");
  EXPECT_LT(interval[0].get<double>(), 0.5);
  EXPECT_GT(interval[1].get<double>(), 0.5);
  EXPECT_LT(p.at("posterior").at("r_hat").get<double>(), 1.05);
  // The held-out row at 200 W is predicted within its interval, and the verification at the
  // fitted absorptivity reproduces every row within two of its uncertainties.
  const nlohmann::json& held = record.at("observations").at(2);
  EXPECT_TRUE(held.at("held_out").get<bool>());
  EXPECT_LT(held.at("predictive_95")[0].get<double>(), at200);
  EXPECT_GT(held.at("predictive_95")[1].get<double>(), at200);
  for (const nlohmann::json& row : record.at("observations")) {
    EXPECT_TRUE(row.at("verification").at("reproduced").get<bool>()) << row.dump(1);
  }
  // The posterior's draws are kept, a column per parameter, and the answer is on the screen.
  const std::string posterior = slurp(out() / "posterior.csv");
  EXPECT_EQ(posterior.substr(0, posterior.find('\n')), "chain,laser.absorptivity");
  EXPECT_NE(run.out.find("fitted laser.absorptivity = 0.5"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("verification: 3 of 3 rows reproduced"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(out() / "design" / "report.html"));
  // The calibration's own report: the answer, the tables and the parity and posterior plots.
  const std::string html = slurp(out() / "report.html");
  EXPECT_NE(html.find("Calibration report"), std::string::npos);
  EXPECT_NE(html.find("fitted laser.absorptivity = 0.5"), std::string::npos);
  for (const char* plot : {"parity", "posterior_marginals"}) {
    EXPECT_TRUE(fs::exists(out() / "plots" / (std::string(plot) + ".png"))) << plot;
  }
}

TEST_F(Calibration, AFittedRowTheFittedModelMissesFailsTheCalibration) {
  // Three times the energy at 250 W that the absorptivity giving 150 W's would absorb: no
  // absorptivity in [0.2, 0.8] meets both rows, so the fit holds at neither and says so.
  const double at150 = truth("150 W");
  const double contradictory = 3.0 * at150 * 250.0 / 150.0;
  const fs::path file =
      write("calibrate.toml", absorptivity_calibration(at150, contradictory, at150 * 200 / 150));
  const auto run =
      run_dmls("--threads 2 calibrate " + file.string() + " -o " + out().string(), folder_);
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("the fitted model does not reproduce rows 1, 2 it was fitted to"),
            std::string::npos)
      << run.out;
  const nlohmann::json record = read_json(out() / "calibration.json");
  for (const nlohmann::json& row : record.at("observations")) {
    if (row.at("held_out").get<bool>()) continue;
    EXPECT_FALSE(row.at("verification").at("reproduced").get<bool>()) << row.dump();
  }
}

TEST_F(Calibration, MistakesAreRefusedAtTheirLineBeforeAnythingIsWritten) {
  const std::string base = tiny_input("") + R"(
[calibration]
samples = 4

[[calibration.parameter]]
key = "laser.absorptivity"
min = 0.2
max = 0.8
prior = "normal"

[[calibration.observation]]
response = "absorbed_energy"
at = "laser.power = 150 W, laser.sped = 800 mm/s"
value = "0.06 J"
uncertainty = "0.001 J"

[[calibration.observation]]
response = "final_mean_temperature"
at = "laser.speed = 1000 mm/s"
relative_to = "laser.speed = 800 mm/s"
ratio = 0.8

[[calibration.observation]]
response = "absorbed_energy"
at = "laser.absorptivity = 0.4"
value = "0.06 J"
uncertainty = "0.001 J"
)";
  const fs::path file = write("calibrate.toml", base);
  const auto run = run_dmls("calibrate " + file.string() + " -o " + out().string(), folder_);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  for (const char* expected :
       {"calibrate.toml:38:9: error: calibration.parameter[1].prior: a normal prior needs "
        "calibration.parameter[1].prior_mean to be set",
        "calibrate.toml:42:6: error: calibration.observation[1].at: 'laser.sped' is not a "
        "numeric key of a simulation input",
        "calibrate.toml:47:12: error: calibration.observation[2].response: a ratio "
        "(relative_to) needs calibration.observation[2].ratio_uncertainty",
        "calibrate.toml:54:6: error: calibration.observation[3].at: laser.absorptivity is a "
        "parameter being fitted; a setting cannot fix it"}) {
    EXPECT_NE(run.err.find(expected), std::string::npos) << expected << "\n" << run.err;
  }
  EXPECT_FALSE(fs::exists(out()));
  // A calibration file holds no campaign section, and a campaign run refuses a calibration.
  const fs::path mixed =
      write("mixed.toml", tiny_input("") +
                              "\n[design]\nsamples = 4\n\n[[design.factor]]\nkey = "
                              "\"laser.power\"\nmin = \"100 W\"\nmax = \"300 W\"\n" +
                              "\n[calibration]\n\n[[calibration.parameter]]\nkey = "
                              "\"laser.absorptivity\"\nmin = 0.2\nmax = 0.8\n" +
                              fmt_row("150 W", 0.06, false));
  const auto refused = run_dmls("calibrate " + mixed.string() + " -o " + out().string(), folder_);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("a calibration file holds no campaign sections"), std::string::npos)
      << refused.err;
  const fs::path calibration = write("only.toml", absorptivity_calibration(0.06, 0.1, 0.08));
  const auto as_campaign = run_dmls(calibration.string() + " -o " + out().string(), folder_);
  EXPECT_EQ(as_campaign.exit_code, 2);
  EXPECT_NE(as_campaign.err.find("run it with `dmls-study calibrate"), std::string::npos)
      << as_campaign.err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(Calibration, ObservationRowsComeFromACsvFileCheckedLineByLine) {
  const std::string header = "response,at,value,uncertainty,held_out,source\n";
  write("rows.csv", header +
                        "absorbed_energy,laser.power = 150 W,0.0627 J,0.00125 J,false,run 1\n"
                        "absorbed_energy,\"laser.power = 250 W, laser.speed = 900 mm/s\","
                        "0.104 J,0.00209 J,,run 2\n"
                        "absorbed_energy,laser.power = 200 W,0.0835 J,0.00167 J,true,\n");
  const fs::path file = write("calibrate.toml", tiny_input("") + R"(
[calibration]
samples = 4
observations_file = "rows.csv"

[[calibration.parameter]]
key = "laser.absorptivity"
min = 0.2
max = 0.8
)");
  const auto planned =
      run_dmls("calibrate " + file.string() + " -o " + out().string() + " --dry-run", folder_);
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  EXPECT_NE(planned.err.find("3 observation(s) at 3 setting(s)"), std::string::npos) << planned.err;
  EXPECT_NE(planned.err.find("laser.power = 250 W, laser.speed = 900 mm/s"), std::string::npos)
      << planned.err;
  // A row in the wrong unit is refused at the key, naming the file's line, before anything is
  // written.
  write("rows.csv", header + "absorbed_energy,laser.power = 150 W,0.0627 W,0.00125 J,false,\n");
  const auto refused = run_dmls("calibrate " + file.string() + " -o " + out().string(), folder_);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("calibrate.toml:33:21: error: calibration.observations_file: "
                             "rows.csv:2: value '0.0627 W': unit 'W' has the wrong dimension"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(Calibration, AKilledCalibrationResumesToTheSameFit) {
  const fs::path file = write("calibrate.toml", absorptivity_calibration(0.0627, 0.1044, 0.0835));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int sink = open("/dev/null", O_WRONLY);
    dup2(sink, STDERR_FILENO);
    dup2(sink, STDOUT_FILENO);
    const std::string output = out().string();
    execl(DMLS_EXECUTABLE, DMLS_EXECUTABLE, "--threads", "2", "calibrate", file.c_str(), "-o",
          output.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Killed once four of the design's simulations are kept.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  std::size_t kept = 0;
  while (std::chrono::steady_clock::now() < deadline && kept < 4) {
    kept = 0;
    if (fs::exists(out() / "design" / "points")) {
      for (const auto& entry : fs::directory_iterator(out() / "design" / "points")) {
        kept += fs::exists(entry.path() / "result.json");
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  ASSERT_GE(kept, 4u) << "the calibration did not get far enough to be killed mid-way";
  ASSERT_FALSE(fs::exists(out() / "calibration.json")) << "it finished before the kill";
  const auto resumed =
      run_dmls("--threads 2 calibrate " + file.string() + " -o " + out().string(), folder_);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("finished before"), std::string::npos) << resumed.err;
  const nlohmann::json once = read_json(out() / "calibration.json");
  // Run again from nothing: the same fit, to the last digit.
  const fs::path fresh = folder_ / "fresh";
  const auto again =
      run_dmls("--threads 2 calibrate " + file.string() + " -o " + fresh.string(), folder_);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const nlohmann::json twice = read_json(fresh / "calibration.json");
  EXPECT_EQ(once.at("parameters"), twice.at("parameters"));
  EXPECT_EQ(once.at("observations"), twice.at("observations"));
}

}  // namespace
