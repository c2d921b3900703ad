// Tests of the tables for people (reports/display_tables.hpp) and the numbers in them
// (reports/display_units.hpp): units in the headers, values scaled to them and rounded as a
// person writes them, texts and missing values kept.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "csv/csv_reader.hpp"
#include "reports/display_tables.hpp"
#include "reports/display_units.hpp"

namespace {

namespace fs = std::filesystem;

TEST(DisplayUnits, RoundedNumbersReadAsAPersonWritesThem) {
  using dmls::reports::rounded;
  EXPECT_EQ(rounded(190.43, 3), "190");
  EXPECT_EQ(rounded(1000.0, 3), "1000");
  EXPECT_EQ(rounded(999.7, 3), "1000");
  EXPECT_EQ(rounded(0.1, 3), "0.1");
  EXPECT_EQ(rounded(0.13619, 3), "0.136");
  EXPECT_EQ(rounded(-0.0281, 3), "-0.0281");
  EXPECT_EQ(rounded(0.0, 3), "0");
  EXPECT_EQ(rounded(13.2741, 5), "13.274");
  EXPECT_EQ(rounded(7.0, 5), "7");
  EXPECT_EQ(rounded(1.3e10, 5), "1.3e+10");
  EXPECT_EQ(rounded(2.5e-6, 3), "2.5e-06");
  EXPECT_EQ(dmls::reports::quantity(8e-5, "m^2/s", 3), "80 mm²/s");
  EXPECT_EQ(dmls::reports::ascii_unit(dmls::reports::display_unit("J/m^3")), "J/mm^3");
}

TEST(DisplayTables, CarryUnitsInTheHeadersAndValuesInThem) {
  const fs::path dir = fs::temp_directory_path() / "dmls_display_tables";
  fs::remove_all(dir);
  fs::create_directories(dir);
  dmls::reports::CampaignFiles files;
  files.directory = dir;
  files.factors = {{"laser.power", "W", 100, 300, false},
                   {"laser.hatch", "m", 6e-5, 1.6e-4, false}};
  files.design = dmls::csv::CsvFile::parse(
      "id,kind,laser.power,laser.hatch,energy_density\n"
      "1,design,187.12345678901234,0.00013619999999999999,13274100000.000002\n",
      "design.csv");
  files.results = dmls::csv::CsvFile::parse(
      "id,kind,laser.power,laser.hatch,status,energy_density,temperature_cv,error\n"
      "1,design,187.12345678901234,0.00013619999999999999,done,13274100000.000002,0.381322,\n"
      "2,design,250,0.0001,failed,,,\"bed, blown up\"\n",
      "results.csv");
  files.responses = {"energy_density", "temperature_cv"};
  files.response_units = {"J/m^3", "1"};
  dmls::reports::write_display_tables(files);
  const auto design = dmls::csv::CsvFile::read(dir / "tables" / "design.csv");
  EXPECT_EQ(design.header(),
            (std::vector<std::string>{"id", "kind", "laser.power [W]", "laser.hatch [mm]",
                                      "energy_density [J/mm^3]"}));
  EXPECT_EQ(design.text(0, "laser.hatch [mm]"), "0.1362");
  EXPECT_EQ(design.text(0, "laser.power [W]"), "187.12");
  EXPECT_EQ(design.text(0, "energy_density [J/mm^3]"), "13.274");
  const auto results = dmls::csv::CsvFile::read(dir / "tables" / "results.csv");
  EXPECT_EQ(results.text(0, "temperature_cv"), "0.38132");
  EXPECT_EQ(results.text(1, "temperature_cv"), "");
  EXPECT_EQ(results.text(1, "error"), "bed, blown up");
  EXPECT_EQ(results.text(1, "id"), "2");
  EXPECT_FALSE(fs::exists(dir / "tables" / "points.csv")) << "the store has no points.csv";
  fs::remove_all(dir);
}

}  // namespace
