// A refused input leaves the file system as it was (issue 26): for every kind of refusal the
// suite knows, the tree of the working folder (every path, its size and its modification time)
// is the same before and after `dmls-study FILE`, `dmls-study simulate FILE` and
// `dmls-study check FILE`, and each exits 2 with a located error.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "campaign/tiny_campaign.hpp"
#include "support/executable.hpp"

namespace {

namespace fs = std::filesystem;

/// Every path under `root` with its size and modification time.
std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> tree(const fs::path& root) {
  std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> entries;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::uintmax_t size = entry.is_regular_file() ? entry.file_size() : 0;
    entries[fs::relative(entry.path(), root).string()] = {size, entry.last_write_time()};
  }
  return entries;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

struct Refusal {
  const char* name;
  std::string text;
  bool campaign = true;  ///< a campaign input (else a simulation input)
};

std::vector<Refusal> refusals() {
  const std::string c = dmls::testing::tiny_campaign(4);
  const std::string simulation = "[laser]\npower = \"200 W\"\n";
  return {
      {"toml syntax", c + "\n[laser\n"},
      {"unknown key", c + "\n[output]\nsnapshots_every = 3\n"},
      {"wrong type", replaced(c, "seed = 3", "seed = \"three\"")},
      {"out of range", replaced(c, "hatch = \"0.06 mm\"", "hatch = \"-1 mm\"")},
      {"bad unit", replaced(c, "hatch = \"0.06 mm\"", "hatch = \"0.06 kg\"")},
      {"unknown preset", replaced(c, "preset = \"15-5PH\"", "preset = \"unobtainium\"")},
      {"spot wider than the bed",
       replaced(c, "spot_diameter = \"120 um\"", "spot_diameter = \"1 mm\"")},
      {"layer thinner than the powder",
       replaced(c, "diameter = \"60 um\"", "diameter = \"200 um\"")},
      {"design too large", replaced(c, "samples = 4", "samples = 4294967298")},
      {"store escaping its root", replaced(c, "name = \"tiny\"", "name = \"../../escape\"")},
      {"factorial too large",
       replaced(c, "method = \"lhs\"", "method = \"factorial\"\nlevels = 400")},
      {"no design factor", c.substr(0, c.find("[[design.factor]]"))},
      {"factor of an unknown key",
       c + "\n[[design.factor]]\nkey = \"laser.powr\"\nmin = 1\nmax = 2\n"},
      {"missing points file",
       replaced(c, "method = \"lhs\"", "method = \"list\"\npoints = \"none.csv\"")},
      {"snapshots filling the disk", c + "\n[output]\nsnapshot_interval = \"1e-12 s\"\n"},
      {"no design point can run", c + "\n[[design.factor]]\nkey = \"laser.spot_diameter\"\nmin = "
                                      "\"0.4 mm\"\nmax = \"1 mm\"\n"},
      {"no design point's bed can be made",
       c + "\n[[design.factor]]\nkey = \"time.step\"\nmin = \"1e-4 s\"\nmax = \"2e-4 s\"\n"},
      {"gas left out of the heat paths",
       c + "\n[atmosphere]\ngas = \"argon\"\n[thermal]\npaths = [\"contact\"]\n"},
      {"unknown heat path", c + "\n[thermal]\npaths = [\"contact\", \"convection\"]\n"},
      {"objective that is no response", c + "\n[optimize]\nobjective = \"beauty\"\n"},
      {"nothing set", "# only a comment\n", false},
      {"simulation: bed of ten million particles", simulation + "[bed]\nlength = \"1 m\"\n", false},
      {"simulation: missing powder file", simulation + "[powder]\nfile = \"none.csv\"\n", false},
      {"simulation: snapshots filling the disk",
       simulation + "[output]\nsnapshot_interval = \"1e-12 s\"\n", false},
      {"simulation: nested too deep", "a = " + std::string(100, '[') + std::string(100, ']') + "\n",
       false},
  };
}

class Refusals : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / "dmls_refusals";
    fs::remove_all(folder_);
    fs::create_directories(work() / "existing");
    std::ofstream(work() / "existing" / "keep.txt") << "a user's file\n";
  }
  void TearDown() override { fs::remove_all(folder_); }
  /// The folder the commands run in, whose tree is compared (their captured output lies
  /// beside it).
  fs::path work() const { return folder_ / "work"; }
  fs::path folder_;
};

TEST_F(Refusals, NoRefusedInputTouchesTheFileSystem) {
  for (const Refusal& r : refusals()) {
    std::ofstream(work() / "input.toml") << r.text;
    const auto before = tree(work());
    std::vector<std::string> commands = {"check input.toml"};
    if (r.campaign) {
      commands.push_back("--threads 2 input.toml");
      commands.push_back("--threads 2 input.toml --dry-run");
    } else {
      commands.push_back("--threads 2 simulate input.toml");
    }
    for (const std::string& command : commands) {
      // In the work folder, so that the default output (out/NAME) would land inside it.
      const dmls::testing::Outcome outcome = dmls::testing::run_command(
          "cd " + work().string() + " && " + DMLS_EXECUTABLE + " " + command, folder_);
      EXPECT_EQ(outcome.exit_code, 2) << r.name << ": " << command << "\n" << outcome.err;
      EXPECT_NE(outcome.err.find("error"), std::string::npos) << r.name << ": " << command;
      EXPECT_EQ(tree(work()), before)
          << r.name << ": `dmls-study " << command << "` changed the file system";
    }
  }
}

}  // namespace
