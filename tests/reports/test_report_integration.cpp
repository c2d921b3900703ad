// The reports end to end, through the executable: a tiny campaign with a surrogate, a refinement
// round, a constrained optimum and its verification writes report.html with every plot drawn and
// embedded and every section filled from the analysis's real files; a report rebuilt from the
// store equals it; the tables of the surrogates' predictions pass through the optimum; a store
// without the analysis says so, and one with a file of another format is refused naming it; a
// point's directory gets a simulation report whose ParaView files parse; a missing gnuplot leaves
// the tables and says which plots were skipped; and a directory that is not an output directory
// is refused.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "campaign/tiny_campaign.hpp"
#include "csv/csv_reader.hpp"
#include "reports/display_units.hpp"
#include "reports/html_page.hpp"
#include "support/executable.hpp"
#include "support/vtk_checks.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::testing::run_dmls;
using dmls::testing::slurp;

/// The campaign tests' tiny campaign with a description, one refinement round and a constraint.
std::string report_campaign() {
  std::string text = dmls::testing::tiny_campaign(3) + R"(
[optimize]
objective = "temperature_cv"
rounds = 1
batch = 1
trade_off = "build_rate"
front_points = 4

[[optimize.constraint]]
response = "build_rate"
min = "50 mm^2/s"
)";
  const std::string seed = "seed = 3\n";
  text.insert(text.find(seed) + seed.size(), "description = \"Report test: a tiny bed.\"\n");
  return text;
}

/// Design points, the refinement point, the verification point.
constexpr int kDesignAndRefinementPoints = 4;
constexpr int kVerificationPoint = 5;

/// One campaign run shared by the tests (it is the slow part; CTest runs the binary as one test).
class ReportOfACampaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Per process, so that a gtest filter run beside the CTest run does not disturb it.
    root_ = fs::temp_directory_path() / ("dmls_report_integration_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    std::ofstream(root_ / "tiny.toml") << report_campaign();
    const auto run = run_dmls(
        "--threads 2 " + (root_ / "tiny.toml").string() + " -o " + store().string(), root_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    end_of_campaign_html_ = slurp(store() / "report.html");
    end_of_campaign_out_ = run.out;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path store() { return root_ / "store"; }
  /// A copy of the store to change without disturbing the other tests.
  static fs::path copy_of_store(const std::string& name) {
    const fs::path copy = root_ / name;
    fs::remove_all(copy);
    fs::copy(store(), copy, fs::copy_options::recursive);
    return copy;
  }

  static fs::path root_;
  static std::string end_of_campaign_html_;
  static std::string end_of_campaign_out_;  ///< what the campaign's run printed on stdout
};
fs::path ReportOfACampaign::root_;
std::string ReportOfACampaign::end_of_campaign_html_;
std::string ReportOfACampaign::end_of_campaign_out_;

/// The PNG files of a plot folder (not descending into sub-folders).
std::vector<fs::path> pictures(const fs::path& folder) {
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".png") found.push_back(entry.path());
  }
  return found;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

TEST_F(ReportOfACampaign, DrawsEveryPlotWithItsTableScriptAndSvg) {
  const std::vector<std::string> expected = {"trade_off",
                                             "design_matrix",
                                             "response_temperature_cv",
                                             "response_peak_particle_temperature",
                                             "point_temperatures",
                                             "objective_history",
                                             "loo_parity_temperature_cv",
                                             "surrogate_map_temperature_cv",
                                             "surrogate_slices_temperature_cv",
                                             "sobol_temperature_cv",
                                             "main_effects_temperature_cv"};
  for (const std::string& name : expected) {
    for (const char* extension : {".gp", ".png", ".svg"}) {
      const fs::path file = store() / "plots" / (name + extension);
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 0u) << file;
    }
  }
  for (const fs::path& png : pictures(store() / "plots")) {
    EXPECT_TRUE(fs::exists(fs::path(png).replace_extension(".svg"))) << png;
    EXPECT_GT(fs::file_size(fs::path(png).replace_extension(".svg")), 0u) << png;
  }
  EXPECT_TRUE(fs::exists(store() / "plots" / "points.csv"));
  EXPECT_TRUE(fs::exists(store() / "plots" / "point_temperatures.csv"));
}

TEST_F(ReportOfACampaign, TheHtmlEmbedsEveryPictureAndReferencesNothingElse) {
  const std::string& html = end_of_campaign_html_;
  std::size_t drawn = pictures(store() / "plots").size();
  for (const auto& entry : fs::directory_iterator(store() / "plots")) {
    if (entry.is_directory()) drawn += pictures(entry.path()).size();
  }
  EXPECT_GT(drawn, 8u);
  EXPECT_EQ(occurrences(html, "src=\"data:image/png;base64,"), drawn);
  EXPECT_EQ(occurrences(html, "src=\""), drawn) << "every src is an embedded image";
  EXPECT_EQ(occurrences(html, "href="), 0u);
  for (const std::string section :
       {"Purpose and inputs", "Design", "Results", "Failed points and warnings", "Model quality",
        "leave-one-out Q²", "Models compared", "Optimum and verification", "at least 50 mm²/s",
        "Verification: point 5 (done)", "(simulated − predicted) / σ",
        "Leave-one-out check of the surrogate of temperature_cv",
        "Response surface of temperature_cv",
        "Slices of the surrogate of temperature_cv through the optimum", "Sensitivity",
        "Sobol' indices of temperature_cv", "Optimisation history",
        "The process of point 5 (verification)", "campaign file SHA-256"}) {
    EXPECT_NE(html.find(section), std::string::npos) << section;
  }
  EXPECT_EQ(html.find("absent"), std::string::npos) << "no analysis file may be missing";
  EXPECT_NE(html.find("dmls-study " DMLS_TEST_VERSION), std::string::npos);
}

nlohmann::json optimum_json(const fs::path& store) {
  return nlohmann::json::parse(slurp(store / "optimum.json"));
}

TEST_F(ReportOfACampaign, TheRunEndsWithTheAnswerInTheFactorsInputUnits) {
  const std::string& out = end_of_campaign_out_;
  const std::size_t at = out.rfind("The answer (");
  ASSERT_NE(at, std::string::npos) << out;
  const std::string answer = out.substr(at);
  const nlohmann::json optimum = optimum_json(store());
  using dmls::reports::rounded;
  const std::string power = rounded(optimum["point"]["laser.power"].get<double>(), 3);
  const std::string speed = rounded(1e3 * optimum["point"]["laser.speed"].get<double>(), 3);
  for (const std::string& expected : std::vector<std::string>{
           "\n  recommended settings: laser.power = " + power + " W",
           ", laser.speed = " + speed + " mm/s (95 % interval ", "\n  predicted temperature_cv: ",
           "\n  verification: point 5, ", "\n  limits: build_rate at least 50 mm²/s (",
           "\n  surrogate of temperature_cv: ", "leave-one-out Q² ", "\n  noise: "}) {
    EXPECT_NE(answer.find(expected), std::string::npos) << expected << " not in\n" << answer;
  }
  // The screen says what optimum.json's answer says, statement by statement, and ends with it.
  for (const auto& s : optimum["answer"]["statements"]) {
    const std::string line =
        "  " + s["label"].get<std::string>() + ": " + s["text"].get<std::string>() + "\n";
    EXPECT_NE(answer.find(line), std::string::npos) << line << " not in\n" << answer;
  }
  const std::size_t last = answer.rfind("\n  warning");
  ASSERT_NE(last, std::string::npos) << answer;
  EXPECT_EQ(answer.find('\n', last + 1), answer.size() - 1) << "the answer is the last line";
}

TEST_F(ReportOfACampaign, OptimumJsonCarriesTheAnswerWithUnits) {
  const nlohmann::json optimum = optimum_json(store());
  const nlohmann::json& settings = optimum.at("answer").at("settings");
  ASSERT_EQ(settings.size(), 2u);
  EXPECT_EQ(settings[0]["factor"], "laser.power");
  EXPECT_EQ(settings[0]["unit"], "W");
  EXPECT_EQ(settings[1]["factor"], "laser.speed");
  EXPECT_EQ(settings[1]["unit"], "mm/s");
  EXPECT_DOUBLE_EQ(settings[1]["value"].get<double>(),
                   1e3 * optimum["point"]["laser.speed"].get<double>());
  EXPECT_EQ(optimum["constraints"][0]["response"], "build_rate");
  EXPECT_EQ(optimum["constraints"][0]["unit"], "m^2/s");
  EXPECT_TRUE(optimum["objective_model"]["loo_q2"].is_number()) << optimum.dump(1);
  EXPECT_EQ(optimum["objective_model"]["points"], kDesignAndRefinementPoints);
}

TEST_F(ReportOfACampaign, TheReportOpensWithTheAnswer) {
  const std::string& html = end_of_campaign_html_;
  const std::size_t answer = html.find("<h2>Answer</h2>");
  const std::size_t inputs = html.find("Purpose and inputs");
  ASSERT_NE(answer, std::string::npos);
  EXPECT_LT(answer, inputs) << "the answer comes before the inputs";
  for (const auto& s : optimum_json(store())["answer"]["statements"]) {
    const std::size_t at = html.find(dmls::reports::html_escaped(s["text"].get<std::string>()));
    EXPECT_LT(at, inputs) << s["text"];
  }
}

TEST_F(ReportOfACampaign, TheTablesForPeopleCarryUnitsAndValuesInThem) {
  using dmls::csv::CsvFile;
  const CsvFile results = CsvFile::read(store() / "results.csv");
  const CsvFile shown = CsvFile::read(store() / "tables" / "results.csv");
  ASSERT_EQ(shown.rows(), results.rows());
  for (const char* column : {"laser.power [W]", "laser.speed [mm/s]", "build_rate [mm^2/s]",
                             "energy_density [J/mm^3]", "temperature_cv", "status"}) {
    EXPECT_TRUE(shown.has_column(column)) << column;
  }
  for (std::size_t r = 0; r < results.rows(); ++r) {
    EXPECT_NEAR(shown.number(r, "laser.speed [mm/s]"), 1e3 * results.number(r, "laser.speed"),
                1e-4 * 1e3 * results.number(r, "laser.speed"));
    EXPECT_NEAR(shown.number(r, "build_rate [mm^2/s]"), 1e6 * results.number(r, "build_rate"),
                1e-4 * 1e6 * results.number(r, "build_rate"));
    EXPECT_LE(shown.text(r, "laser.speed [mm/s]").size(), 6u) << "5 significant digits";
  }
  EXPECT_TRUE(CsvFile::read(store() / "tables" / "design.csv").has_column("laser.speed [mm/s]"));
  EXPECT_TRUE(fs::exists(store() / "tables" / "points.csv"));
}

TEST_F(ReportOfACampaign, ARebuiltReportEqualsTheOneWrittenAtTheEnd) {
  const auto rebuilt = run_dmls("report " + store().string(), root_);
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.err;
  EXPECT_TRUE(slurp(store() / "report.html") == end_of_campaign_html_);
}

TEST_F(ReportOfACampaign, TheChosenPointsParaviewFilesParse) {
  const fs::path folder = store() / "paraview";
  ASSERT_TRUE(fs::exists(folder / "particles.pvd"));
  std::size_t particle_files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".vtp") continue;
    const std::string xml = slurp(entry.path());
    const auto arrays = dmls::testing::decoded_arrays(xml);
    EXPECT_FALSE(arrays.empty()) << entry.path();
    const std::size_t points = dmls::testing::xml_count(xml, "NumberOfPoints");
    for (const auto& a : arrays) {
      if (a.name == "Points" || a.name == "temperature" || a.name == "radius") {
        EXPECT_EQ(dmls::testing::tuples(a), points) << entry.path() << " " << a.name;
      }
    }
    particle_files += entry.path().filename().string().starts_with("particles_") ? 1 : 0;
    if (std::string(DMLS_TEST_XMLLINT).empty()) continue;
    EXPECT_EQ(
        std::system((std::string(DMLS_TEST_XMLLINT) + " --noout " + entry.path().string()).c_str()),
        0)
        << entry.path();
  }
  EXPECT_GE(particle_files, 2u);
  EXPECT_EQ(occurrences(slurp(folder / "particles.pvd"), "<DataSet "), particle_files);
  EXPECT_TRUE(fs::exists(folder / "walls.vtp"));
  EXPECT_TRUE(fs::exists(folder / "scan_path_layer1.vtp"));
}

TEST_F(ReportOfACampaign, TheHistoryNamesEachStageOfTheCampaign) {
  const dmls::csv::CsvFile history =
      dmls::csv::CsvFile::read(store() / "plots" / "objective_history.csv");
  ASSERT_EQ(history.rows(), static_cast<std::size_t>(kVerificationPoint));
  EXPECT_EQ(history.text(0, "stage"), "design");
  EXPECT_EQ(history.text(kDesignAndRefinementPoints - 1, "stage"), "round 1");
  EXPECT_EQ(history.text(kVerificationPoint - 1, "stage"), "verification");
  const std::string script = slurp(store() / "plots" / "objective_history.gp");
  EXPECT_NE(script.find("set label \"round 1\""), std::string::npos);
}

TEST_F(ReportOfACampaign, TheBestSoFarCountsOnlyPointsThatMeetTheConstraints) {
  const dmls::csv::CsvFile history =
      dmls::csv::CsvFile::read(store() / "plots" / "objective_history.csv");
  const dmls::csv::CsvFile results = dmls::csv::CsvFile::read(store() / "results.csv");
  // The campaign's constraint, build_rate >= 50 mm^2/s, with its limit as the campaign converted
  // it: the optimum lies on it, and 50e-6 written here differs from 50 * 1e-6 in the last bit.
  const auto optimum = nlohmann::json::parse(slurp(store() / "optimum.json"));
  const double limit = optimum["constraints"][0]["limit"];
  EXPECT_NEAR(limit, 50e-6, 1e-15);
  double best = NAN;
  for (std::size_t r = 0; r < history.rows(); ++r) {
    std::size_t row = 0;
    while (results.number(row, "id") != history.number(r, "id")) ++row;
    const bool feasible = results.number(row, "build_rate") >= limit;
    EXPECT_EQ(history.number(r, "feasible"), feasible ? 1.0 : 0.0) << r;
    const double value = history.number(r, "temperature_cv");
    if (feasible && !(value >= best)) best = value;
    if (std::isnan(best)) {
      EXPECT_TRUE(std::isnan(history.number(r, "best_so_far"))) << r;
    } else {
      EXPECT_EQ(history.number(r, "best_so_far"), best) << r;
    }
  }
}

/// The linear interpolation of column `y` at x = `at` along column `x` (sorted).
double interpolated(const dmls::csv::CsvFile& table, const std::string& x, const std::string& y,
                    double at) {
  for (std::size_t r = 1; r < table.rows(); ++r) {
    const double x0 = table.number(r - 1, x), x1 = table.number(r, x);
    if (at < x0 || at > x1) continue;
    const double w = (at - x0) / (x1 - x0);
    return (1 - w) * table.number(r - 1, y) + w * table.number(r, y);
  }
  ADD_FAILURE() << at << " is outside the table's " << x;
  return NAN;
}

TEST_F(ReportOfACampaign, TheSurrogatesTablesComeFromTheFitAndPassThroughTheOptimum) {
  using dmls::csv::CsvFile;
  const CsvFile loo = CsvFile::read(store() / "analysis" / "loo_temperature_cv.csv");
  const CsvFile results = CsvFile::read(store() / "results.csv");
  ASSERT_EQ(loo.rows(), static_cast<std::size_t>(kDesignAndRefinementPoints));
  std::vector<double> observed = loo.numbers("observed"), simulated;
  for (std::size_t r = 0; r < results.rows(); ++r) {
    if (results.text(r, "kind") != "verification") {
      simulated.push_back(results.number(r, "temperature_cv"));
    }
  }
  std::sort(observed.begin(), observed.end());
  std::sort(simulated.begin(), simulated.end());
  EXPECT_EQ(observed, simulated);

  const CsvFile grid = CsvFile::read(store() / "analysis" / "surrogate_grid_temperature_cv.csv");
  EXPECT_EQ(grid.header(),
            (std::vector<std::string>{"laser.power", "laser.speed", "mean", "sd", "margin"}));
  EXPECT_EQ(grid.rows(), 41u * 41u);
  // The margin is the build-rate constraint's, v h / 50 mm^2/s - 1 (h = 0.06 mm), exactly.
  for (std::size_t r = 0; r < grid.rows(); ++r) {
    const double rate = grid.number(r, "laser.speed") * 0.06e-3;
    EXPECT_NEAR(grid.number(r, "margin"), rate / 50e-6 - 1.0, 1e-12) << "row " << r;
  }

  const auto optimum = nlohmann::json::parse(slurp(store() / "optimum.json"));
  const double predicted = optimum.at("objective");
  for (const std::string key : {"laser.power", "laser.speed"}) {
    const CsvFile slice =
        CsvFile::read(store() / "analysis" / ("slice_temperature_cv_" + key + ".csv"));
    const std::vector<double> mean = slice.numbers("mean");
    const double range =
        *std::max_element(mean.begin(), mean.end()) - *std::min_element(mean.begin(), mean.end());
    const double at = optimum.at("point").at(key);
    EXPECT_NEAR(interpolated(slice, key, "mean", at), predicted, 1e-6 * range) << key;
  }
}

TEST_F(ReportOfACampaign, APredictionOutsideTheResponsesRangeIsDrawnAtTheBoundAndSaidSo) {
  // temperature_cv is at least 0 (surrogate.json's range); a grid whose mean dips below 0 over
  // a quarter of the map is drawn at 0 there, and the caption says so.
  using dmls::csv::CsvFile;
  const fs::path dir = copy_of_store("below_the_range");
  const auto surrogates = nlohmann::json::parse(slurp(dir / "surrogate.json"));
  bool found = false;
  for (const auto& r : surrogates.at("responses")) {
    if (r.at("name") != "temperature_cv") continue;
    found = true;
    EXPECT_EQ(r.at("range").at(0).get<double>(), 0.0);
    EXPECT_TRUE(r.at("range").at(1).is_null()) << "no upper bound";
  }
  ASSERT_TRUE(found);
  const fs::path grid_file = dir / "analysis" / "surrogate_grid_temperature_cv.csv";
  const CsvFile grid = CsvFile::read(grid_file);
  std::ofstream out(grid_file);
  out << "laser.power,laser.speed,mean,sd\n";
  for (std::size_t r = 0; r < grid.rows(); ++r) {
    out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", grid.number(r, "laser.power"),
                       grid.number(r, "laser.speed"), r < grid.rows() / 4 ? -0.5 : 0.3,
                       grid.number(r, "sd"));
  }
  out.close();
  fs::remove_all(dir / "plots");
  const auto run = run_dmls("report " + dir.string(), root_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The drawn table is in gnuplot's grid form (a blank line after each scan): its third column.
  std::ifstream drawn_file(dir / "plots" / "surrogate_map_temperature_cv.csv");
  std::string line;
  std::getline(drawn_file, line);  // the header
  double lowest = INFINITY;
  while (std::getline(drawn_file, line)) {
    if (line.empty()) continue;
    std::stringstream cells(line);
    std::string cell;
    for (int column = 0; column < 3; ++column) std::getline(cells, cell, ',');
    lowest = std::min(lowest, std::stod(cell));
  }
  EXPECT_EQ(lowest, 0.0);
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("The surrogate's mean leaves the range temperature_cv can take, [0, "
                      "none], over 25 % of the map: it is drawn at the bound there."),
            std::string::npos);
}

TEST_F(ReportOfACampaign, TheMapShadesWhatTheConstraintsExcludeAndDrawsTheirBoundary) {
  // Build rate v h >= 50 mm^2/s at h = 0.06 mm excludes speeds below 833.3 mm/s: the drawn
  // boundary lies on that speed everywhere, and the caption says how much of the map is out.
  std::ifstream drawn(store() / "plots" / "boundary_temperature_cv.csv");
  ASSERT_TRUE(drawn) << "no boundary table";
  std::string line;
  std::getline(drawn, line);
  EXPECT_EQ(line, "x,y");
  int points = 0;
  while (std::getline(drawn, line)) {
    if (line.empty()) continue;
    ++points;
    EXPECT_NEAR(std::stod(line.substr(line.find(',') + 1)), 50.0 / 0.06, 1e-6) << line;
  }
  EXPECT_GE(points, 2 * 40) << "one segment per grid cell along the line";
  EXPECT_NE(end_of_campaign_html_.find("Grey crosses: settings the optimisation's "
                                       "constraints exclude (17 % of the map"),
            std::string::npos);
}

TEST_F(ReportOfACampaign, TheTradeOffFollowsTheAnswer) {
  const std::string& html = end_of_campaign_html_;
  const std::size_t trade_off = html.find("<h2>The trade-off</h2>");
  ASSERT_NE(trade_off, std::string::npos);
  EXPECT_LT(html.find("<h2>Answer</h2>"), trade_off);
  EXPECT_LT(trade_off, html.find("Purpose and inputs"));
  EXPECT_TRUE(fs::exists(store() / "tables" / "pareto.csv"));
  EXPECT_NE(slurp(store() / "tables" / "pareto.csv").find("build_rate [mm^2/s]"),
            std::string::npos);
}

TEST_F(ReportOfACampaign, AStoreWithoutTheAnalysisSaysSo) {
  const fs::path dir = copy_of_store("without_analysis");
  for (const char* file : {"surrogate.json", "optimum.json", "analysis/sensitivity.csv"}) {
    fs::remove(dir / file);
  }
  fs::remove_all(dir / "plots");
  const auto run = run_dmls("report " + dir.string(), root_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string html = slurp(dir / "report.html");
  for (const char* notice : {"No surrogate was fitted (surrogate.json is absent)",
                             "No optimum was computed (optimum.json is absent)",
                             "No sensitivity analysis was made (sensitivity.csv is absent)"}) {
    EXPECT_NE(html.find(notice), std::string::npos) << notice;
  }
  EXPECT_LT(html.find("No optimum was computed yet (optimum.json is absent)"),
            html.find("Purpose and inputs"))
      << "the answer's place says why it is empty";
  EXPECT_EQ(run.out.find("The answer"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir / "plots" / "loo_parity_temperature_cv.png"));
}

TEST_F(ReportOfACampaign, AnAnalysisFileOfAnotherFormatIsRefusedNamingIt) {
  const fs::path dir = copy_of_store("other_format");
  std::ofstream(dir / "surrogate.json") << R"({"responses": {"temperature_cv": {}}})";
  const auto run = run_dmls("report " + dir.string(), root_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("surrogate.json"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("dmls-campaign-surrogates"), std::string::npos) << run.err;
}

TEST_F(ReportOfACampaign, WithoutGnuplotTheTablesAreWrittenAndTheSkippedPlotsNamed) {
  const fs::path dir = copy_of_store("without_gnuplot");
  fs::remove_all(dir / "plots");
  const std::string command = "DMLS_GNUPLOT=/nonexistent/gnuplot " + std::string(DMLS_EXECUTABLE) +
                              " report " + dir.string() + " >" + (root_ / "out.txt").string() +
                              " 2>" + (root_ / "err.txt").string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_TRUE(pictures(dir / "plots").empty());
  EXPECT_TRUE(fs::exists(dir / "plots" / "points.csv"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "design_matrix.gp"));
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("Plot not drawn: gnuplot was not found (looked for '/nonexistent/gnuplot'"),
            std::string::npos);
  EXPECT_NE(html.find("apt-get install gnuplot-nox"), std::string::npos);
  EXPECT_NE(slurp(root_ / "err.txt").find("plot skipped: design_matrix"), std::string::npos);
}

TEST_F(ReportOfACampaign, APointsDirectoryGetsASimulationReport) {
  const fs::path point = copy_of_store("point") / "points" / "000001";
  const auto run = run_dmls("report " + point.string(), root_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string html = slurp(point / "report.html");
  EXPECT_NE(html.find("Simulation report"), std::string::npos);
  EXPECT_EQ(occurrences(html, "src=\"data:image/png;base64,"), 4u);
  for (const char* name : {"temperature_history", "bed_top_temperature", "bed_top_heat_flow",
                           "bed_section_temperature"}) {
    EXPECT_GT(fs::file_size(point / "plots" / (std::string(name) + ".png")), 0u) << name;
  }
  EXPECT_TRUE(fs::exists(point / "paraview" / "particles.pvd"));
  // The top view draws the scan area the tiny campaign sets: a 0.06 mm margin on its
  // 0.36 x 0.3 mm bed.
  const auto summary = nlohmann::json::parse(slurp(point / "summary.json"));
  EXPECT_NEAR(summary.at("scan_area").at("x_min").get<double>(), 0.06e-3, 1e-12);
  EXPECT_NEAR(summary.at("scan_area").at("y_max").get<double>(), 0.24e-3, 1e-12);
  const std::string script = slurp(point / "plots" / "bed_top_temperature.gp");
  EXPECT_NE(script.find("set object 1 rect from 0.06,0.06 to 0.3,0.24"), std::string::npos)
      << script;
  EXPECT_NE(html.find("The dashed rectangle is the scan area (0.24 x 0.18 mm)"), std::string::npos);
}

TEST(ReportCommand, RefusesADirectoryThatIsNoOutput) {
  const fs::path dir = fs::temp_directory_path() / "dmls_report_not_a_store";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto empty = run_dmls("report " + dir.string(), dir);
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("neither a campaign store"), std::string::npos) << empty.err;
  const auto missing = run_dmls("report " + (dir / "nothing").string(), dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no such directory"), std::string::npos) << missing.err;
}

}  // namespace
