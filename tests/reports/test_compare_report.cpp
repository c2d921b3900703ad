// Tests of `dmls-study compare` (reports/compare_report.hpp and the files it is made of): input
// files compared key by key, points matched across two stores and their differences judged
// against the noise, the text and the page, and the refusals. Most stores here are written by
// hand, so that each difference is known; the last tests run tiny simulations and campaigns.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "campaign/tiny_campaign.hpp"
#include "csv/csv_reader.hpp"
#include "csv/text_file.hpp"
#include "reports/campaign_files.hpp"
#include "reports/compare_report.hpp"
#include "reports/input_differences.hpp"
#include "reports/report_error.hpp"
#include "reports/shared_points.hpp"
#include "reports/text_table.hpp"
#include "store/hdf5_writer.hpp"
#include "support/executable.hpp"

namespace {

namespace fs = std::filesystem;
using namespace dmls::reports;

// ---- input files key by key -------------------------------------------------------------------

constexpr const char* kCampaignA = R"([campaign]
name = "fake"
replicates = 3

[laser]
absorptivity = 0.35
spot_diameter = "100 um"

[[design.factor]]
key = "laser.power"
min = "100 W"
max = "300 W"

[[design.factor]]
key = "laser.hatch"
min = "0.06 mm"
max = "0.16 mm"
)";

/// kCampaignA with another absorptivity.
std::string campaign_b() {
  std::string text = kCampaignA;
  text.replace(text.find("0.35"), 4, "0.38");
  return text;
}

TEST(InputDifferences, ListOnlyTheKeysThatDiffer) {
  const auto differences =
      input_differences(input_keys(kCampaignA, "a.toml"), input_keys(campaign_b(), "b.toml"));
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_EQ(differences[0].name, "laser.absorptivity");
  EXPECT_EQ(differences[0].first, "0.35");
  EXPECT_EQ(differences[0].second, "0.38");
  EXPECT_TRUE(input_differences(input_keys(kCampaignA, "a"), input_keys(kCampaignA, "a")).empty());
}

TEST(InputDifferences, FlattenToDottedKeysWithValuesAsWritten) {
  const std::vector<InputKey> keys = input_keys(kCampaignA, "a.toml");
  const auto value = [&keys](const std::string& name) {
    const auto it = std::find_if(keys.begin(), keys.end(),
                                 [&name](const InputKey& k) { return k.name == name; });
    return it == keys.end() ? std::string("(absent)") : it->value;
  };
  EXPECT_EQ(value("laser.spot_diameter"), "100 um") << "a string keeps its unit, not its quotes";
  EXPECT_EQ(value("campaign.replicates"), "3");
  EXPECT_EQ(value("design.factor[laser.hatch].max"), "0.16 mm");
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys.front().name, "campaign.name") << "the keys come in the file's order";
  EXPECT_EQ(keys.back().name, "design.factor[laser.hatch].max");
}

TEST(InputDifferences, KeysOfOneFileOnlyAndFactorsInAnotherOrder) {
  // B sets a seed A leaves to its default, and lists the factors the other way round.
  const std::string b = R"([campaign]
name = "fake"
replicates = 3
seed = 8

[laser]
absorptivity = 0.35
spot_diameter = "100 um"

[[design.factor]]
key = "laser.hatch"
min = "0.06 mm"
max = "0.16 mm"

[[design.factor]]
key = "laser.power"
min = "100 W"
max = "300 W"
)";
  const auto differences = input_differences(input_keys(kCampaignA, "a"), input_keys(b, "b"));
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_EQ(differences[0].name, "campaign.seed");
  EXPECT_FALSE(differences[0].first.has_value());
  EXPECT_EQ(differences[0].second, "8");
}

TEST(InputDifferences, StagesWithoutANameAreToldApartByPlace) {
  const auto differences = input_differences(
      input_keys("[[stage]]\ntype = \"deposit\"\n[[stage]]\ntype = \"laser\"\n", "a"),
      input_keys("[[stage]]\ntype = \"deposit\"\n[[stage]]\ntype = \"hold\"\n", "b"));
  ASSERT_EQ(differences.size(), 1u);
  EXPECT_EQ(differences[0].name, "stage[2].type");
}

TEST(InputDifferences, TextThatIsNotTomlIsAReportError) {
  EXPECT_THROW(input_keys("[laser\npower = 3", "broken.toml"), ReportError);
}

// ---- shared points and the noise --------------------------------------------------------------

TEST(SharedPoints, MatchWithinARelativeTolerance) {
  const dmls::csv::CsvFile a = dmls::csv::CsvFile::parse(
      "id,laser.power,laser.hatch\n1,200,0.0001\n2,150,0.00008\n3,250,0.00012\n", "a");
  // B's point 1 is A's 2 to the last bits, its 2 is A's 1 shifted by 1e-6 (another setting), its
  // 3 is A's 1 exactly.
  const dmls::csv::CsvFile b = dmls::csv::CsvFile::parse(
      "id,laser.power,laser.hatch\n1,150.00000000001,0.00008\n2,200.0002,0.0001\n3,200,0.0001\n",
      "b");
  const std::vector<SharedPoint> shared = shared_points(a, b, {"laser.power", "laser.hatch"});
  ASSERT_EQ(shared.size(), 2u);
  EXPECT_EQ(shared[0].first_id, 1);
  EXPECT_EQ(shared[0].second_id, 3);
  EXPECT_EQ(shared[1].first_id, 2);
  EXPECT_EQ(shared[1].second_id, 1);
}

TEST(SharedPoints, ADifferenceIsJudgedAgainstTheCombinedNoise) {
  // 2 sqrt(3² + 4²) = 10.
  EXPECT_EQ(noise_verdict(10.5, 3.0, 4.0), NoiseVerdict::beyond);
  EXPECT_EQ(noise_verdict(-10.5, 3.0, 4.0), NoiseVerdict::beyond);
  EXPECT_EQ(noise_verdict(9.5, 3.0, 4.0), NoiseVerdict::within);
  EXPECT_EQ(noise_verdict(0.0, 0.0, 0.0), NoiseVerdict::within);
  EXPECT_EQ(noise_verdict(5.0, NAN, 4.0), NoiseVerdict::unknown) << "one bed: no standard error";
}

TEST(TextTable, ColumnsLineUpOverCharactersOfMoreThanOneByte) {
  EXPECT_EQ(display_width("1.5 ± 0.2 mm²"), 13u);
  const std::string table = aligned_table({"name", "value"}, {{"a", "1 ± 2"}, {"bb", "10"}},
                                          {ColumnAlignment::left, ColumnAlignment::right});
  EXPECT_EQ(table,
            "name  value\n"
            "----  -----\n"
            "a     1 ± 2\n"
            "bb       10\n");
}

// ---- two stores written by hand ---------------------------------------------------------------

/// One point of a hand-written store: its setting and each response's mean and standard error
/// over 3 replicates (sd = se * sqrt(3)).
struct FakePoint {
  int id;
  double power, hatch;
  double temperature, temperature_se;
  double fraction, fraction_se;
};

/// A campaign store with the files compare reads: campaign.toml, manifest.json, design.csv,
/// results.csv, points.csv and campaign.h5 (the responses' units).
void write_store(const fs::path& dir, const std::string& campaign,
                 const std::vector<FakePoint>& points) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "campaign.toml") << campaign;
  std::string manifest_points;
  for (const FakePoint& p : points) {
    manifest_points +=
        fmt::format("{}[{},{}]", manifest_points.empty() ? "" : ",", p.power, p.hatch);
  }
  std::ofstream(dir / "manifest.json") << R"({"campaign": "fake", "method": "lhs",
 "intent": {"description": "", "objective": null, "sense": "minimize", "html": true,
            "plots": true, "paraview": true},
 "factors": [
  {"key": "laser.power", "unit": "W", "min": 100, "max": 300, "log": false},
  {"key": "laser.hatch", "unit": "m", "min": 6e-5, "max": 1.6e-4, "log": false}],
 "points": [)" << manifest_points << "]}\n";
  std::ofstream design(dir / "design.csv");
  std::ofstream results(dir / "results.csv");
  std::ofstream means(dir / "points.csv");
  design << "id,kind,laser.power,laser.hatch\n";
  results << "id,replicate,kind,laser.power,laser.hatch,status,peak_mean_temperature,"
             "sintered_fraction,error\n";
  means << "id,kind,laser.power,laser.hatch,n,peak_mean_temperature_mean,"
           "peak_mean_temperature_sd,peak_mean_temperature_se,sintered_fraction_mean,"
           "sintered_fraction_sd,sintered_fraction_se\n";
  const double root3 = std::sqrt(3.0);
  for (const FakePoint& p : points) {
    const std::string setting = fmt::format("{},design,{:.17g},{:.17g}", p.id, p.power, p.hatch);
    design << setting << "\n";
    for (int r = 1; r <= 3; ++r) {
      results << fmt::format("{},{},design,{:.17g},{:.17g},done,{},{},\n", p.id, r, p.power,
                             p.hatch, p.temperature, p.fraction);
    }
    means << fmt::format("{},3,{},{},{},{},{},{}\n", setting, p.temperature,
                         p.temperature_se * root3, p.temperature_se, p.fraction,
                         p.fraction_se * root3, p.fraction_se);
  }
  dmls::store::Hdf5Writer h5(dir / "campaign.h5", dmls::store::Hdf5Writer::Mode::create);
  h5.group("/points/000001/responses");
  h5.write("/points/000001/responses/peak_mean_temperature", std::vector<double>{1.0}, "K");
  h5.write("/points/000001/responses/sintered_fraction", std::vector<double>{1.0}, "1");
}

const ComparisonSection& section(const Comparison& c, const std::string& title) {
  const auto it = std::find_if(c.sections.begin(), c.sections.end(),
                               [&title](const ComparisonSection& s) { return s.title == title; });
  if (it == c.sections.end()) throw std::runtime_error("no section " + title);
  return *it;
}

std::vector<const ComparisonTable*> tables(const ComparisonSection& s) {
  std::vector<const ComparisonTable*> found;
  for (const ComparisonBlock& b : s.blocks) {
    if (const auto* t = std::get_if<ComparisonTable>(&b)) found.push_back(t);
  }
  return found;
}

const ComparisonTable& table_with_caption(const ComparisonSection& s, const std::string& caption) {
  for (const ComparisonTable* t : tables(s)) {
    if (t->caption == caption) return *t;
  }
  throw std::runtime_error("no table " + caption);
}

std::string cell(const ComparisonTable& t, std::size_t row, const std::string& column) {
  const auto c = std::find(t.header.begin(), t.header.end(), column);
  if (c == t.header.end()) throw std::runtime_error("no column " + column);
  return t.rows.at(row).at(static_cast<std::size_t>(c - t.header.begin()));
}

class CompareStores : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder per test: CTest runs the tests of this fixture side by side.
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / (std::string("dmls_compare_") + test->name());
    fs::remove_all(root_);
    // Point 1 differs by 100 K with a noise of 2 sqrt(5² + 5²) = 14 K: beyond the noise.
    // Point 2 differs by 5 K: within. B's point 2 is a setting A never ran; B's 4 is A's 3.
    write_store(a(), kCampaignA,
                {{1, 200, 1e-4, 1000, 5, 0.40, 0.01},
                 {2, 150, 8e-5, 900, 5, 0.30, 0.01},
                 {3, 250, 1.2e-4, 1200, 5, 0.50, 0.01}});
    write_store(b(), campaign_b(),
                {{1, 200, 1e-4, 1100, 5, 0.41, 0.01},
                 {2, 260, 1.2e-4, 1300, 5, 0.55, 0.01},
                 {3, 150, 8e-5, 905, 5, 0.30, 0.01},
                 {4, 250, 1.2e-4, 1200, 5, 0.50, 0.01}});
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path a() const { return root_ / "a"; }
  fs::path b() const { return root_ / "b"; }
  fs::path root_;
};

TEST_F(CompareStores, TheDifferingKeyIsListedAndOnlyIt) {
  const Comparison comparison = compare_outputs(a(), b());
  const auto inputs = tables(section(comparison, "Inputs that differ"));
  ASSERT_EQ(inputs.size(), 1u);
  ASSERT_EQ(inputs[0]->rows.size(), 1u);
  EXPECT_EQ(inputs[0]->rows[0], (std::vector<std::string>{"laser.absorptivity", "0.35", "0.38"}));
}

TEST_F(CompareStores, SharedPointsAreMatchedAndDifferencesJudgedAgainstTheNoise) {
  const Comparison comparison = compare_outputs(a(), b());
  const ComparisonSection& shared = section(comparison, "Responses at shared points");
  const ComparisonTable& t = table_with_caption(shared, "peak_mean_temperature (K)");
  ASSERT_EQ(t.rows.size(), 3u) << "A's points 1, 2, 3 are B's 1, 3, 4; B's 2 is not shared";
  EXPECT_EQ(cell(t, 0, "point"), "1");
  EXPECT_EQ(cell(t, 1, "point"), "2 / 3");
  EXPECT_EQ(cell(t, 2, "point"), "3 / 4");
  EXPECT_EQ(cell(t, 0, "laser.hatch (mm)"), "0.1") << "factors in their display units";
  EXPECT_EQ(cell(t, 0, "B − A"), "+100");
  EXPECT_EQ(cell(t, 0, "beyond the noise"), "yes");
  EXPECT_EQ(cell(t, 1, "B − A"), "+5");
  EXPECT_EQ(cell(t, 1, "beyond the noise"), "no");
  EXPECT_EQ(cell(t, 2, "beyond the noise"), "no");
  EXPECT_EQ(cell(t, 0, "A mean ± sd"), "1000 ± 8.7");
  const ComparisonTable& summary = *tables(shared).front();
  EXPECT_EQ(cell(summary, 0, "response"), "peak_mean_temperature (K)");
  EXPECT_EQ(cell(summary, 0, "beyond the noise"), "1 of 3");
  EXPECT_EQ(cell(summary, 1, "beyond the noise"), "0 of 3") << "0.01 against a noise of 0.028";
}

TEST_F(CompareStores, TextAndPageShowTheSameComparison) {
  const Comparison comparison = compare_outputs(a(), b());
  const std::string text = comparison_text(comparison);
  EXPECT_NE(text.find("laser.absorptivity  0.35  0.38"), std::string::npos) << text;
  EXPECT_NE(text.find("Responses at shared points\n=========================="), std::string::npos)
      << text;
  const std::string html = comparison_html(comparison);
  EXPECT_NE(html.find("<td>laser.absorptivity</td><td>0.35</td><td>0.38</td>"), std::string::npos);
  EXPECT_NE(html.find("peak_mean_temperature (K)"), std::string::npos);
}

TEST_F(CompareStores, DifferentDesignsShareNoPointsAndSaySo) {
  write_store(b(), campaign_b(), {{1, 210, 1e-4, 1100, 5, 0.41, 0.01}});
  const Comparison comparison = compare_outputs(a(), b());
  const ComparisonSection& shared = section(comparison, "Responses at shared points");
  EXPECT_TRUE(tables(shared).empty());
  ASSERT_FALSE(shared.blocks.empty());
  const auto* notice = std::get_if<ComparisonNotice>(&shared.blocks.front());
  ASSERT_NE(notice, nullptr);
  EXPECT_NE(notice->text.find("no point of A"), std::string::npos) << notice->text;
}

TEST_F(CompareStores, TheReportsFollowTheIntentTheStoreRecordedNotTheFile) {
  // The manifest, written with the input's defaults resolved, is what the reports act on: a
  // campaign file saying nothing of plots does not override a recorded `plots = false`.
  const fs::path manifest = a() / "manifest.json";
  auto json = nlohmann::json::parse(dmls::csv::read_text(manifest));
  json["intent"]["plots"] = false;
  json["intent"]["objective"] = "sintered_fraction";
  json["intent"]["sense"] = "maximize";
  std::ofstream(manifest) << json.dump();
  const dmls::reports::CampaignFiles files = dmls::reports::read_campaign_files(a());
  EXPECT_FALSE(files.intent.plots);
  EXPECT_TRUE(files.intent.html);
  EXPECT_EQ(files.intent.objective, "sintered_fraction");
  EXPECT_TRUE(files.intent.maximize);
  // A store from before the intent was recorded is refused with what to do.
  json.erase("intent");
  std::ofstream(manifest) << json.dump();
  try {
    dmls::reports::read_campaign_files(a());
    FAIL() << "read a manifest without an intent";
  } catch (const ReportError& refused) {
    EXPECT_NE(std::string(refused.what()).find("run the campaign again"), std::string::npos)
        << refused.what();
  }
}

TEST_F(CompareStores, ADirectoryThatIsNeitherIsRefused) {
  const fs::path neither = root_ / "neither";
  fs::create_directories(neither);
  try {
    compare_outputs(a(), neither);
    FAIL() << "compared a directory that is neither a store nor a simulation's output";
  } catch (const ReportError& refused) {
    EXPECT_NE(std::string(refused.what()).find(neither.string() + ": neither a campaign store"),
              std::string::npos)
        << refused.what();
  }
  EXPECT_THROW(compare_outputs(root_ / "absent", a()), ReportError);
}

TEST_F(CompareStores, ACampaignAndASimulationAreRefused) {
  const fs::path simulation = root_ / "simulation";
  fs::create_directories(simulation);
  std::ofstream(simulation / "summary.json") << R"({"stages": []})";
  try {
    compare_outputs(simulation, a());
    FAIL() << "compared a campaign with a simulation";
  } catch (const ReportError& refused) {
    EXPECT_NE(std::string(refused.what()).find("is a campaign store and"), std::string::npos)
        << refused.what();
  }
}

TEST_F(CompareStores, TheCommandPrintsWritesThePageAndExitsWithTwoOnBadDirectories) {
  const fs::path page = root_ / "pages" / "compare.html";
  const dmls::testing::Outcome ok = dmls::testing::run_dmls(
      "compare " + a().string() + " " + b().string() + " -o " + page.string(), root_);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("laser.absorptivity"), std::string::npos) << ok.out;
  EXPECT_NE(dmls::testing::slurp(page).find("<h2>Responses at shared points</h2>"),
            std::string::npos);

  fs::create_directories(root_ / "neither");
  const dmls::testing::Outcome bad = dmls::testing::run_dmls(
      "compare " + a().string() + " " + (root_ / "neither").string(), root_);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("dmls-study compare: error: "), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("neither a campaign store"), std::string::npos) << bad.err;
  EXPECT_EQ(dmls::testing::run_dmls("compare " + a().string(), root_).exit_code, 2)
      << "one directory is bad usage";
}

// ---- real simulations and campaigns -----------------------------------------------------------

/// The tiny campaign's simulation: its sections before [design].
std::string tiny_simulation() {
  std::string text = dmls::testing::tiny_campaign(2);
  text = text.substr(text.find("[material]"));
  return text.substr(0, text.find("[design]"));
}

TEST(CompareRuns, TwoSimulationsCompareTheirInputCopiesAndHeadlineNumbers) {
  const fs::path root = fs::temp_directory_path() / "dmls_compare_simulations";
  fs::remove_all(root);
  fs::create_directories(root);
  std::string cooler = tiny_simulation();  // half the default 300 W
  cooler.replace(cooler.find("[laser]\n"), 8, "[laser]\npower = \"150 W\"\n");
  std::ofstream(root / "a.toml") << tiny_simulation();
  std::ofstream(root / "b.toml") << cooler;
  for (const char* name : {"a", "b"}) {
    const auto run = dmls::testing::run_dmls(
        fmt::format("simulate {0}/{1}.toml -o {0}/{1}", root.string(), name), root);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::exists(root / name / "input.toml")) << "simulate keeps a copy of its input";
  }
  const Comparison comparison = compare_outputs(root / "a", root / "b");
  const auto inputs = tables(section(comparison, "Inputs that differ"));
  ASSERT_EQ(inputs.size(), 1u);
  ASSERT_EQ(inputs[0]->rows.size(), 1u);
  EXPECT_EQ(inputs[0]->rows[0], (std::vector<std::string>{"laser.power", "(not set)", "150 W"}));
  const ComparisonTable& headline =
      *tables(section(comparison, "Headline numbers (summary.json)")).front();
  const auto row = std::find_if(headline.rows.begin(), headline.rows.end(),
                                [](const auto& r) { return r[0] == "peak mean temperature"; });
  ASSERT_NE(row, headline.rows.end());
  EXPECT_EQ((*row)[3].front(), '-') << "less power heats the bed less";
  fs::remove_all(root);
}

TEST(CompareRuns, TwoTinyCampaignsShareTheirDesignPoints) {
  const fs::path root = fs::temp_directory_path() / "dmls_compare_campaigns";
  fs::remove_all(root);
  fs::create_directories(root);
  std::string other = dmls::testing::tiny_campaign(3);
  other.replace(other.find("[laser]\n"), 8, "[laser]\nabsorptivity = 0.5\n");
  std::ofstream(root / "a.toml") << dmls::testing::tiny_campaign(3);
  std::ofstream(root / "b.toml") << other;
  for (const char* name : {"a", "b"}) {
    const auto run =
        dmls::testing::run_dmls(fmt::format("{0}/{1}.toml -o {0}/{1}", root.string(), name), root);
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  const Comparison comparison = compare_outputs(root / "a", root / "b");
  const auto inputs = tables(section(comparison, "Inputs that differ"));
  ASSERT_EQ(inputs.size(), 1u);
  EXPECT_EQ(inputs[0]->rows.size(), 1u);
  const ComparisonSection& shared = section(comparison, "Responses at shared points");
  ASSERT_FALSE(tables(shared).empty()) << comparison_text(comparison);
  const ComparisonTable& summary = *tables(shared).front();
  EXPECT_EQ(cell(summary, 0, "points"), "3") << "the same seed gives the same design";
  fs::remove_all(root);
}

}  // namespace
