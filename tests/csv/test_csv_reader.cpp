// Tests of the CSV reader (csv/csv_reader.hpp): it reads back what CsvTable writes, quoted
// texts included; numbers by column name, NaN for text; and clear errors for a missing column or a
// ragged row.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "csv/csv_reader.hpp"
#include "csv/csv_table.hpp"

namespace {

using dmls::csv::CsvFile;

TEST(CsvFile, ReadsBackWhatCsvTableWrites) {
  dmls::csv::CsvTable table({"id", "status", "value", "error"});
  table.add_row({1LL, "done", 0.1, std::string()});
  table.add_row({2LL, "failed", NAN, "blew up, \"badly\"\non two lines"});
  std::ostringstream text;
  table.write(text);
  const CsvFile csv = CsvFile::parse(text.str(), "t.csv");
  ASSERT_EQ(csv.rows(), 2u);
  EXPECT_EQ(csv.number(0, "value"), 0.1);
  EXPECT_TRUE(std::isnan(csv.number(1, "value")));
  EXPECT_EQ(csv.text(1, "error"), "blew up, \"badly\"\non two lines");
  EXPECT_TRUE(std::isnan(csv.number(0, "status")));
  EXPECT_EQ(csv.numbers("id"), (std::vector<double>{1.0, 2.0}));
}

TEST(CsvFile, NamesTheFileInItsErrors) {
  EXPECT_THROW(CsvFile::parse("", "empty.csv"), std::runtime_error);
  try {
    CsvFile::parse("a,b\n1\n", "ragged.csv");
    FAIL() << "a ragged row was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.csv: row 2"), std::string::npos) << e.what();
  }
  const CsvFile csv = CsvFile::parse("a,b\n1,2\n", "t.csv");
  EXPECT_THROW(csv.number(0, "c"), std::runtime_error);
}

}  // namespace
