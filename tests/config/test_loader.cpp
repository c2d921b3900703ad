// The strict loader: every class of input error with its message and location, and the
// resolution of defaults, presets, units and arrays of tables.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "campaign/plan/study_schema.hpp"
#include "config/config_support.hpp"
#include "config/loader.hpp"

namespace dmls::config {
namespace {

using testing::parse;
using testing::problems_of;

/// Exactly one problem, at `line`:`column`, whose formatted text contains `fragment`.
void expect_single_problem(std::string_view text, std::uint32_t line, std::uint32_t column,
                           const std::string& fragment) {
  const auto problems = problems_of(text);
  ASSERT_EQ(problems.size(), 1u) << (problems.empty() ? "" : problems[0].format());
  EXPECT_EQ(problems[0].where.file, "case.toml");
  EXPECT_EQ(problems[0].where.line, line) << problems[0].format();
  EXPECT_EQ(problems[0].where.column, column) << problems[0].format();
  EXPECT_NE(problems[0].format().find(fragment), std::string::npos) << problems[0].format();
}

TEST(Loader, EmptyFileResolvesToTheReferenceModel) {
  const Config config = parse("");
  EXPECT_DOUBLE_EQ(config.real("material.density"), 7800.0);
  EXPECT_DOUBLE_EQ(config.real("material.youngs_modulus"), 190e9);
  EXPECT_DOUBLE_EQ(config.real("material.poisson_ratio"), 0.3);
  EXPECT_DOUBLE_EQ(config.real("material.restitution"), 0.7);
  EXPECT_DOUBLE_EQ(config.real("material.friction"), 0.05);
  EXPECT_DOUBLE_EQ(config.real("material.conductivity"), 22.6);
  EXPECT_DOUBLE_EQ(config.real("material.heat_capacity"), 460.0);
  EXPECT_DOUBLE_EQ(config.real("powder.diameter"), 30e-6);
  EXPECT_DOUBLE_EQ(config.real("bed.initial_temperature"), 294.16);
  EXPECT_DOUBLE_EQ(config.real("bed.gravity"), 9.81);
  EXPECT_DOUBLE_EQ(config.real("bed.length"), 1.8e-3);
  EXPECT_DOUBLE_EQ(config.real("bed.width"), 0.9e-3);
  EXPECT_DOUBLE_EQ(config.real("laser.spot_diameter"), 300e-6);
  EXPECT_EQ(config.find("material.density")->origin, Origin::preset);
  EXPECT_EQ(config.find("laser.power")->origin, Origin::fallback);
  // Softened contacts by default, for a DEM step ~200 times longer (docs/process-model.md).
  EXPECT_DOUBLE_EQ(config.real("material.mechanics_youngs_modulus"), 5e6);
  EXPECT_FALSE(config.is_campaign());
  EXPECT_EQ(config.find("campaign.seed"), nullptr);
}

TEST(Loader, DefaultStagesAreTheReferenceCycle) {
  const Config config = parse("");
  ASSERT_EQ(config.entries("stage"), 4u);
  EXPECT_EQ(config.text("stage[1].type"), "deposit");
  EXPECT_EQ(config.text("stage[2].type"), "recoat");
  EXPECT_EQ(config.text("stage[3].type"), "laser");
  EXPECT_EQ(config.text("stage[4].type"), "hold");
  EXPECT_TRUE(config.has_value("stage[1].settle_speed"));
  EXPECT_TRUE(config.has_value("stage[2].blade_speed"));
  EXPECT_EQ(config.find("stage[1].blade_speed"), nullptr);
  EXPECT_TRUE(config.has_value("stage[4].duration"));
}

TEST(Loader, QuantitiesWithUnitsAreConvertedToSi) {
  const Config config = parse(R"(
[laser]
power = "250 W"
speed = "800 mm/s"
hatch = "0.1 mm"
hatch_angle = "90 deg"
[powder]
diameter = "30 um"
[bed]
initial_temperature = "21 degC"
[material]
youngs_modulus = "190 GPa"
density = "7.8 g/cm3"
conductivity = "22.6 W/m/K"
)");
  EXPECT_DOUBLE_EQ(config.real("laser.power"), 250.0);
  EXPECT_NEAR(config.real("laser.speed"), 0.8, 1e-15);
  EXPECT_NEAR(config.real("laser.hatch"), 1e-4, 1e-19);
  EXPECT_NEAR(config.real("laser.hatch_angle"), std::numbers::pi / 2, 1e-14);
  EXPECT_NEAR(config.real("powder.diameter"), 30e-6, 1e-20);
  EXPECT_NEAR(config.real("bed.initial_temperature"), 294.15, 1e-12);
  EXPECT_NEAR(config.real("material.youngs_modulus"), 190e9, 1e-3);
  EXPECT_NEAR(config.real("material.density"), 7800.0, 1e-9);
  EXPECT_EQ(config.find("laser.speed")->written, "800 mm/s");
  EXPECT_EQ(config.find("laser.speed")->origin, Origin::file);
  EXPECT_EQ(config.find("laser.speed")->where.line, 4u);
}

TEST(Loader, PlainNumbersAreSi) {
  const Config config = parse("[laser]\npower = 120\nspeed = 1.2\n");
  EXPECT_DOUBLE_EQ(config.real("laser.power"), 120.0);
  EXPECT_DOUBLE_EQ(config.real("laser.speed"), 1.2);
}

TEST(Loader, PresetFillsUnsetMaterialKeysAndFileOverrides) {
  const Config config = parse("[material]\npreset = \"Ti-6Al-4V\"\nfriction = 0.2\n");
  EXPECT_LT(config.real("material.density"), 5000.0);  // titanium, not steel
  EXPECT_EQ(config.find("material.density")->origin, Origin::preset);
  EXPECT_EQ(config.find("material.density")->origin_detail, "Ti-6Al-4V");
  EXPECT_DOUBLE_EQ(config.real("material.friction"), 0.2);
  EXPECT_EQ(config.find("material.friction")->origin, Origin::file);
}

TEST(Loader, TheInconel718PresetGivesTheBulletinsValuesAsAUserWouldTypeThem) {
  // The Special Metals bulletin in its own units: a file that types them sets what the preset
  // gives, so the preset holds the bulletin's values.
  const Config preset = parse("[material]\npreset = \"IN718\"\n");
  const Config typed = parse(
      "[material]\ndensity = \"0.296 lb/in^3\"\nyoungs_modulus = \"29.0 Msi\"\n"
      "solidus = \"2300 degF\"\nliquidus = \"2437 degF\"\n");
  for (const char* key :
       {"material.density", "material.youngs_modulus", "material.solidus", "material.liquidus"}) {
    SCOPED_TRACE(key);
    EXPECT_EQ(preset.find(key)->origin, Origin::preset);
    // The preset rounds to the bulletin's digits: 8190 kg/m^3 for 8193, 199.9 GPa for 199.95.
    EXPECT_NEAR(preset.real(key), typed.real(key), 5e-4 * typed.real(key));
  }
}

TEST(Loader, AChoiceTypedInAnotherCaseSuggestsItself) {
  expect_single_problem("[material]\npreset = \"in718\"\n", 2, 10, "did you mean IN718?");
}

TEST(Loader, ARingSourceNeedsAnInnerDiameterBelowItsSpot) {
  expect_single_problem("[laser]\nsource = \"ring\"\n", 2, 10,
                        "laser.source: 'ring' needs laser.ring_inner_diameter to be set");
  expect_single_problem(
      "[laser]\nsource = \"ring\"\nspot_diameter = \"100 um\"\nring_inner_diameter = \"0.1 mm\"\n",
      3, 17, "must be larger than laser.ring_inner_diameter");
  EXPECT_NO_THROW(
      parse("[laser]\nsource = \"ring\"\nspot_diameter = \"100 um\"\nring_inner_diameter = "
            "\"60 um\"\n"));
}

TEST(Loader, UnknownKeySuggestsTheNearestOne) {
  expect_single_problem("[laser]\npwer = 300\n", 2, 1,
                        "laser.pwer: unknown key; did you mean laser.power?");
}

TEST(Loader, UnknownSectionSuggestsTheNearestOne) {
  expect_single_problem("[lazer]\npower = 300\n", 1, 2,
                        "lazer: unknown section; did you mean laser?");
}

TEST(Loader, KeyInTheWrongSectionPointsToItsSection) {
  expect_single_problem("[laser]\ndiameter = 3e-5\n", 2, 1, "did you mean powder.diameter?");
}

TEST(Loader, UnknownKeyWithoutNeighbourGetsNoSuggestion) {
  const auto problems = problems_of("[laser]\nfrobnicate_everything = 1\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].format(), "case.toml:2:1: error: laser.frobnicate_everything: unknown key");
}

TEST(Loader, AKeyOrSectionSetTwiceIsRefusedAtTheSecond) {
  // A dotted name in quotes is a single TOML key, so TOML lets "laser.power" stand beside
  // [laser] power; both used to be kept and one of them ignored without a word (found while
  // writing the fuzzing target, tests/fuzz/).
  expect_single_problem("\"laser.power\" = 200\n[laser]\npower = 100\n", 1, 17,
                        "laser.power: is set twice (also at line 3)");
  expect_single_problem(
      "\"design.factor\" = [{key = \"laser.speed\", min = 0.5, max = 1}]\n[campaign]\n"
      "[[design.factor]]\nkey = \"laser.power\"\nmin = 100\nmax = 200\n",
      1, 1, "design.factor: is set twice (also at line 3)");
  // A name in quotes alone is that key, as before.
  EXPECT_DOUBLE_EQ(parse("\"laser.power\" = 200\n").real("laser.power"), 200.0);
}

TEST(Loader, WrongTypeNamesTheExpectedOne) {
  expect_single_problem("[laser]\npower = true\n", 2, 9, "expected a quantity");
  expect_single_problem("[bed]\nlayers = 2.5\n", 2, 10, "expected a whole number, got a number");
  expect_single_problem("[time]\nforce_step = \"yes\"\n", 2, 14, "expected true or false");
  expect_single_problem("laser = 3\n", 1, 9, "is a section");
}

TEST(Loader, UnitOfTheWrongDimensionIsAnError) {
  expect_single_problem("[laser]\nspeed = \"300 W\"\n", 2, 9,
                        "laser.speed: unit 'W' has the wrong dimension; expected a unit "
                        "convertible to m/s");
  expect_single_problem("[material]\nrestitution = \"0.5 m\"\n", 2, 15, "expected a pure number");
}

TEST(Loader, UnknownUnitAndNonNumbersAreErrors) {
  expect_single_problem("[laser]\npower = \"300 blorps\"\n", 2, 9, "unknown unit 'blorps'");
  expect_single_problem("[laser]\npower = \"lots\"\n", 2, 9, "'lots' is not a quantity");
  expect_single_problem("[laser]\npower = nan\n", 2, 9, "not a finite number");
  expect_single_problem("[laser]\npower = inf\n", 2, 9, "not a finite number");
}

TEST(Loader, ValuesOutOfRangeAreErrorsNotClamped) {
  expect_single_problem("[powder]\ndiameter = \"-30 um\"\n", 2, 12,
                        "powder.diameter: -30 um is outside the allowed range (0 um, inf)");
  // A bare number is in SI, and so is the message.
  expect_single_problem("[powder]\ndiameter = -3e-05\n", 2, 12,
                        "powder.diameter: -3e-05 m is outside the allowed range (0, inf)");
  expect_single_problem("[thermal]\nsintering_temperature = \"-300 degC\"\n", 2, 25,
                        "-300 degC is outside the allowed range (-273.15 degC, inf)");
  expect_single_problem("[material]\nrestitution = 0\n", 2, 15, "outside the allowed range (0, 1]");
  expect_single_problem("[material]\nrestitution = 1.2\n", 2, 15, "outside the allowed range");
  expect_single_problem("[material]\npoisson_ratio = 0.5\n", 2, 17, "range (-1, 0.5)");
  expect_single_problem("[material]\npoisson_ratio = -1\n", 2, 17, "range (-1, 0.5)");
  expect_single_problem("[laser]\nabsorptivity = 1.01\n", 2, 16, "range [0, 1]");
  expect_single_problem("[bed]\nlayers = 0\n", 2, 10, "range [1, 1000000]");
  EXPECT_DOUBLE_EQ(parse("[material]\nrestitution = 1\n").real("material.restitution"), 1.0);
  EXPECT_DOUBLE_EQ(parse("[material]\npoisson_ratio = -0.99\n").real("material.poisson_ratio"),
                   -0.99);
}

TEST(Loader, CountsAreBoundedSoThatNoneWraps) {
  // The engine and the analysis count layers, rounds and batches in an int: 4294967297 was taken
  // as 1, and a design factor on bed.layers up to 1e300 gave a point a value no 64-bit integer
  // holds (undefined behaviour in Config::set; found with the fuzzing target).
  expect_single_problem("[bed]\nlayers = 4294967297\n", 2, 10,
                        "outside the allowed range [1, 1000000]");
  expect_single_problem(
      "[campaign]\n[[stage]]\ntype = \"deposit\"\n[[design.factor]]\nkey = \"bed.layers\"\n"
      "min = 1\nmax = 1e300\ninteger = true\n",
      7, 7, "outside the allowed range [1, 1000000]");
  const std::string optimised =
      "[campaign]\n[[design.factor]]\nkey = \"laser.power\"\nmin = 100\nmax = 200\n[optimize]\n"
      "objective = \"temperature_cv\"\n";
  expect_single_problem(optimised + "rounds = 4294967297\n", 8, 10,
                        "outside the allowed range [0, 100000]");
  expect_single_problem(optimised + "batch = 4294967297\n", 8, 9,
                        "outside the allowed range [1, 100000]");
}

TEST(Loader, ChoiceMustBeOneOfTheWords) {
  expect_single_problem(
      "[laser]\nsource = \"gausian\"\n", 2, 10,
      "'gausian' is not one of rosenthal, gaussian, tophat, ring; did you mean gaussian?");
  expect_single_problem("[material]\npreset = \"unobtainium\"\n", 2, 10, "is not one of 15-5PH");
}

TEST(Loader, TomlSyntaxErrorIsLocated) {
  const auto problems = problems_of("[laser]\npower = = 3\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].where.line, 2u);
  EXPECT_GT(problems[0].where.column, 0u);
  EXPECT_NE(problems[0].format().find("TOML syntax"), std::string::npos);
}

TEST(Loader, AllProblemsAreReportedInFileOrder) {
  const auto problems =
      problems_of("[material]\nrestitution = 7\n[laser]\npwer = 3\nspeed = \"1 K\"\n");
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].where.line, 2u);
  EXPECT_EQ(problems[1].where.line, 4u);
  EXPECT_EQ(problems[2].where.line, 5u);
}

TEST(Loader, StagesAreCheckedByType) {
  const Config config = parse(R"(
[[stage]]
type = "deposit"
settle_speed = "2 mm/s"
[[stage]]
type = "hold"
duration = "3 ms"
)");
  EXPECT_EQ(config.entries("stage"), 2u);
  EXPECT_DOUBLE_EQ(config.real("stage[1].settle_speed"), 2e-3);
  EXPECT_DOUBLE_EQ(config.real("stage[2].duration"), 3e-3);
  expect_single_problem("[[stage]]\ntype = \"hold\"\nblade_speed = 1\n", 3, 1,
                        "stage[1].blade_speed: is not a key of a 'hold' stage");
  expect_single_problem("[[stage]]\nduration = 1\n", 1, 1, "stage[1].type: missing");
  expect_single_problem("[[stage]]\ntype = \"hold\"\nduraton = 1\n", 3, 1,
                        "unknown key; did you mean duration?");
  expect_single_problem("[stage]\ntype = \"hold\"\n", 1, 1, "must be an array of tables");
}

TEST(Loader, CampaignFactorsTakeTheUnitOfTheirKey) {
  const Config config = parse(R"(
[campaign]
name = "t"
[[design.factor]]
key = "laser.power"
min = "100 W"
max = "0.3 kW"
[[design.factor]]
key = "laser.hatch"
min = "0.1 mm"
max = 2e-4
)");
  EXPECT_TRUE(config.is_campaign());
  ASSERT_EQ(config.entries("design.factor"), 2u);
  EXPECT_DOUBLE_EQ(config.real("design.factor[1].max"), 300.0);
  EXPECT_NEAR(config.real("design.factor[2].min"), 1e-4, 1e-19);
  EXPECT_EQ(config.text("design.factor[1].scale"), "linear");
  EXPECT_EQ(config.integer("campaign.seed"), 1);
}

TEST(Loader, CampaignFactorErrors) {
  const std::string head = "[campaign]\n[[design.factor]]\n";
  expect_single_problem(head + "key = \"laser.pwer\"\nmin = 1\nmax = 2\n", 3, 7,
                        "'laser.pwer' is not a numeric input key; did you mean laser.power?");
  expect_single_problem(head + "key = \"laser.source\"\nmin = 1\nmax = 2\n", 3, 7,
                        "is not a numeric input key");
  expect_single_problem(head + "key = \"laser.power\"\nmin = \"1 m\"\nmax = 2\n", 4, 7,
                        "expected a unit convertible to W");
  expect_single_problem(head + "key = \"laser.power\"\nmin = -1\nmax = 2\n", 4, 7,
                        "outside the allowed range (0, inf)");
  expect_single_problem(head + "key = \"laser.power\"\nmin = 300\nmax = 100\n", 5, 7,
                        "must be larger than design.factor[1].min");
  expect_single_problem(head + "key = \"laser.power\"\nmin = 100\n", 2, 1,
                        "design.factor[1].max: required key is missing");
  expect_single_problem("[campaign]\nname = \"x\"\n", 0, 0, "at least one [[design.factor]]");
}

TEST(Loader, AHatchThatMakesTooManyScanLinesIsRefused) {
  // A hatch of 1e-14 m made `check` build a scan path of 1e11 lines (16 GB in 100 s), one of
  // 1e-300 m a line count no integer holds (undefined behaviour; found with the fuzzing target).
  const std::string too_many = "more than the 1000000 a run may scan";
  expect_single_problem("[laser]\nhatch = \"1e-14 m\"\n", 2, 9, too_many);
  expect_single_problem("[laser]\nhatch = 1e-300\n", 2, 9, too_many);
  // Over all layers, and over a design's box.
  expect_single_problem("[bed]\nlayers = 100000\nheight = \"1 km\"\n", 2, 10, too_many);
  expect_single_problem(
      "[campaign]\n[[design.factor]]\nkey = \"laser.hatch\"\nmin = \"1e-12 m\"\nmax = \"0.1 mm\"\n",
      4, 7, too_many);
  // A cycle without a laser stage scans nothing.
  EXPECT_NO_THROW(parse("[[stage]]\ntype = \"deposit\"\n[laser]\nhatch = \"1e-14 m\"\n"));
}

TEST(Loader, CrossKeyRulesAreChecked) {
  expect_single_problem("[material]\nliquidus = \"1300 degC\"\n", 2, 12,
                        "must be larger than material.solidus");
  expect_single_problem("[laser]\nspot_diameter = \"2 mm\"\n", 2, 17, "larger than the bed");
  expect_single_problem("[powder]\ndistribution = \"normal\"\n", 2, 16,
                        "'normal' needs powder.diameter_sd");
  expect_single_problem(R"([powder]
distribution = "table"
table_diameters = ["20 um", "40 um"]
table_mass_fractions = [0.5, 0.4]
)",
                        4, 24, "sum to 0.9");
}

TEST(Loader, MessagesShowValuesInTheUnitsTheFileWroteThem) {
  struct Case {
    std::string input;
    int line, column;
    std::string message;
  };
  const std::vector<Case> cases = {
      // Each value in its key's unit as written; the bed's sides both in the unit of the side the
      // file wrote (here bed.width is the default, 0.9 mm).
      {"[laser]\nspot_diameter = \"0.2 km\"\n[bed]\nlength = \"1.2 mm\"\n", 2, 17,
       "the spot (0.2 km) is larger than the bed (1.2 mm x 0.9 mm)"},
      {"[laser]\nmargin = \"450 um\"\n[bed]\nwidth = \"0.08 cm\"\n", 2, 10,
       "a margin of 450 um leaves no scan area on a 0.18 cm x 0.08 cm bed"},
      // Neither side written: each in SI with the prefix that reads best.
      {"[laser]\nmargin = \"0.5 mm\"\n", 2, 10,
       "a margin of 0.5 mm leaves no scan area on a 1.8 mm x 900 um bed"},
      {"[bed]\nlayers = 3\nlayer_thickness = \"0.1 mm\"\nheight = \"250 um\"\n", 2, 10,
       "3 layers of 0.1 mm do not fit below the side walls (250 um high)"},
      // A design factor's bounds in their own units.
      {"[campaign]\n[[design.factor]]\nkey = \"laser.power\"\nmin = \"0.2 kW\"\nmax = \"150 W\"\n",
       5, 7, "150 W must be larger than design.factor[1].min (0.2 kW)"},
  };
  for (const Case& c : cases) expect_single_problem(c.input, c.line, c.column, c.message);
}

TEST(Loader, ALayerThinnerThanTheSmallestParticleIsRefused) {
  // Mono powder: every particle stands above the layer, so the recoat would leave nothing.
  expect_single_problem("[bed]\nlayer_thickness = \"25 um\"\n", 2, 19,
                        "the layer (25 um) is thinner than the smallest particle "
                        "(powder.diameter = 30 um)");
  expect_single_problem(R"([powder]
distribution = "table"
table_diameters = ["40 um", "60 um"]
table_mass_fractions = [0.5, 0.5]
[bed]
layer_thickness = "30 um"
)",
                        6, 19, "smallest particle (powder.table_diameters = 40 um)");
  // Legitimate: thinner than the largest particle only; no recoat; no lower truncation.
  EXPECT_NO_THROW(parse(R"([powder]
distribution = "table"
table_diameters = ["20 um", "60 um"]
table_mass_fractions = [0.5, 0.5]
[bed]
layer_thickness = "30 um"
)"));
  EXPECT_NO_THROW(
      parse("[bed]\nlayer_thickness = \"25 um\"\n[[stage]]\ntype = \"deposit\"\n"
            "[[stage]]\ntype = \"laser\"\n"));
  EXPECT_NO_THROW(
      parse("[powder]\ndistribution = \"normal\"\ndiameter_sd = \"5 um\"\n"
            "[bed]\nlayer_thickness = \"25 um\"\n"));
}

TEST(Loader, ATableOfSizesIsRangeCheckedElementByElement) {
  // Found by the fuzzer (2026-12-23): a diameter of "00 um" passed the loader and reached the
  // engine's own check, whose std::invalid_argument left `check` with "critical:" and exit 1.
  const auto zero = problems_of(
      "[powder]\ndistribution = \"table\"\ntable_diameters = [\"00 um\", \"60 um\"]\n"
      "table_mass_fractions = [0.5, 0.5]\n");
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].format(),
            "case.toml:3:19: error: powder.table_diameters: 00 um is outside the "
            "allowed range (0 um, inf)");
  const auto negative = problems_of(
      "[powder]\ndistribution = \"table\"\ntable_diameters = [\"30 um\", \"60 um\"]\n"
      "table_mass_fractions = [1.5, -0.5]\n");
  ASSERT_FALSE(negative.empty());
  EXPECT_EQ(negative[0].key, "powder.table_mass_fractions");
}

TEST(Loader, PathsAreRelativeToTheInputFile) {
  const Config config = parse_input("[powder]\nfile = \"beds/bed.csv\"\n", "cases/a/case.toml",
                                    dmls::campaign::study_schema());
  EXPECT_EQ(config.text("powder.file"), "cases/a/beds/bed.csv");
}

TEST(Loader, LoadInputReadsFilesAndReportsUnreadableOnes) {
  const auto folder = std::filesystem::temp_directory_path() / "dmls_loader_test";
  std::filesystem::create_directories(folder);
  const auto file = folder / "case.toml";
  std::ofstream(file) << "[laser]\npower = \"111 W\"\n";
  EXPECT_DOUBLE_EQ(load_input(file, dmls::campaign::study_schema()).real("laser.power"), 111.0);
  try {
    load_input(folder / "missing.toml", dmls::campaign::study_schema());
    FAIL() << "a missing file was accepted";
  } catch (const InputError& rejected) {
    EXPECT_NE(rejected.diagnostics().at(0).format().find("missing.toml: error: cannot read"),
              std::string::npos);
  }
  std::filesystem::remove_all(folder);
}

TEST(Loader, SetOverridesWithinRangeOnly) {
  Config config = parse("");
  config.set("laser.power", 150.0);
  EXPECT_DOUBLE_EQ(config.real("laser.power"), 150.0);
  EXPECT_EQ(config.find("laser.power")->origin, Origin::design);
  EXPECT_THROW(config.set("laser.power", -1.0), InputError);
  EXPECT_THROW(config.set("laser.source", 1.0), InputError);
  EXPECT_THROW(config.set("bed.layers", 1.5), InputError);
  config.set("bed.layers", 3.0);
  EXPECT_EQ(config.integer("bed.layers"), 3);
}

}  // namespace
}  // namespace dmls::config
