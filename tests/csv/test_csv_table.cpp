// Tests of the CSV writer (csv/csv_table.hpp): exact text, RFC 4180 quoting, numbers that read
// back exactly and the atomic write to a file.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "csv/csv_table.hpp"

namespace {

using dmls::csv::csv_cell_text;
using dmls::csv::CsvCell;
using dmls::csv::CsvTable;

std::string text_of(const CsvTable& table) {
  std::ostringstream out;
  table.write(out);
  return out.str();
}

double parse_double(const std::string& text) {
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "'" << text << "' is not entirely a number";
  return number;
}

TEST(CsvTableText, HeaderOnly) {
  const CsvTable table({"x", "y", "z"});
  EXPECT_EQ(table.rows(), 0u);
  EXPECT_EQ(table.header(), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(text_of(table), "x,y,z\n");
}

TEST(CsvTableText, HeaderAndRows) {
  CsvTable table({"run", "power", "label"});
  table.add_row({1LL, 300.0, std::string("baseline")});
  table.add_row({2LL, 187.5, std::string("low")});
  table.add_row({-3LL, -0.25, std::string("")});
  EXPECT_EQ(table.rows(), 3u);
  EXPECT_EQ(text_of(table),
            "run,power,label\n"
            "1,300,baseline\n"
            "2,187.5,low\n"
            "-3,-0.25,\n");
}

TEST(CsvTableText, IntegersAreWrittenInFull) {
  EXPECT_EQ(csv_cell_text(CsvCell{0LL}), "0");
  EXPECT_EQ(csv_cell_text(CsvCell{9007199254740993LL}), "9007199254740993");  // 2^53 + 1
  EXPECT_EQ(csv_cell_text(CsvCell{std::numeric_limits<long long>::max()}), "9223372036854775807");
  EXPECT_EQ(csv_cell_text(CsvCell{std::numeric_limits<long long>::min()}), "-9223372036854775808");
}

TEST(CsvTableQuoting, Rfc4180) {
  // Fields with a comma, a double quote or a line break are enclosed in double quotes, and a
  // double quote inside is written twice (RFC 4180, section 2, rules 6 and 7).
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("plain")}), "plain");
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("with space")}), "with space");
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("a,b")}), "\"a,b\"");
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("say \"hi\"")}), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("\"")}), "\"\"\"\"");
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("line 1\nline 2")}), "\"line 1\nline 2\"");
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("cr\r\nlf")}), "\"cr\r\nlf\"");
  EXPECT_EQ(csv_cell_text(CsvCell{std::string("")}), "");
}

TEST(CsvTableQuoting, HeaderAndCellsInATable) {
  CsvTable table({"name", "power, W", "note"});
  table.add_row({std::string("a \"quoted\" word"), 300.0, std::string("two\nlines")});
  EXPECT_EQ(text_of(table),
            "name,\"power, W\",note\n"
            "\"a \"\"quoted\"\" word\",300,\"two\nlines\"\n");
}

TEST(CsvTableNumbers, DoublesRoundTripExactly) {
  const std::vector<double> numbers = {
      0.1,
      1.0 / 3.0,
      2.0 / 3.0,
      1e-300,
      6.02214076e23,
      std::numbers::pi,
      -std::numbers::e,
      0.30000000000000004,  // 0.1 + 0.2
      123456789.123456789,
      5e-324,  // the smallest subnormal
      std::numeric_limits<double>::min(),
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::lowest(),
      std::nextafter(1.0, 2.0),
      0.0,
  };
  CsvTable table({"value"});
  for (const double number : numbers) {
    SCOPED_TRACE(testing::Message() << std::hexfloat << number);
    const std::string text = csv_cell_text(CsvCell{number});
    EXPECT_EQ(text.find(','), std::string::npos);
    EXPECT_EQ(parse_double(text), number) << "written as " << text;
    table.add_row({number});
  }
  // The same through a whole table: every line after the header reads back to its number.
  std::istringstream lines(text_of(table));
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(line, "value");
  for (const double number : numbers) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(parse_double(line), number) << "written as " << line;
  }
  EXPECT_FALSE(std::getline(lines, line));
}

TEST(CsvTableNumbers, RandomDoublesRoundTripExactly) {
  std::mt19937_64 random(2024);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double number = std::ldexp(mantissa(random), exponent(random));
    const std::string text = csv_cell_text(CsvCell{number});
    ASSERT_EQ(parse_double(text), number) << "written as " << text;
  }
}

TEST(CsvTableNumbers, NegativeZeroKeepsItsSign) {
  const double back = parse_double(csv_cell_text(CsvCell{-0.0}));
  EXPECT_EQ(back, 0.0);
  EXPECT_TRUE(std::signbit(back));
}

TEST(CsvTableRows, LengthMismatchThrows) {
  CsvTable table({"a", "b", "c"});
  EXPECT_THROW(table.add_row({1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(table.add_row({1.0, 2.0, 3.0, 4.0}), std::invalid_argument);
  EXPECT_THROW(table.add_row({}), std::invalid_argument);
  EXPECT_EQ(table.rows(), 0u);  // nothing was added
  EXPECT_NO_THROW(table.add_row({1.0, 2LL, std::string("three")}));
  EXPECT_EQ(table.rows(), 1u);
  EXPECT_EQ(text_of(table), "a,b,c\n1,2,three\n");
}

class CsvTableFile : public testing::Test {
 protected:
  void SetUp() override {
    std::random_device device;
    folder_ = std::filesystem::temp_directory_path() /
              ("dmls_test_csv_table_" + std::to_string(device()) + "_" +
               testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder_);
    ASSERT_TRUE(std::filesystem::create_directories(folder_));
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }

  static std::string read(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::vector<std::filesystem::path> entries() const {
    std::vector<std::filesystem::path> found;
    for (const auto& entry : std::filesystem::directory_iterator(folder_)) {
      found.push_back(entry.path().filename());
    }
    return found;
  }

  std::filesystem::path folder_;
};

TEST_F(CsvTableFile, WriteCreatesTheFileAndNoTemporary) {
  CsvTable table({"x", "label"});
  table.add_row({0.1, std::string("a,b")});
  const std::filesystem::path file = folder_ / "table.csv";
  ASSERT_NO_THROW(table.write(file));
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_EQ(read(file), "x,label\n0.10000000000000001,\"a,b\"\n");
  EXPECT_FALSE(std::filesystem::exists(folder_ / "table.csv.tmp"));
  EXPECT_EQ(entries(), (std::vector<std::filesystem::path>{"table.csv"}));
}

TEST_F(CsvTableFile, WriteReplacesAnExistingFile) {
  const std::filesystem::path file = folder_ / "table.csv";
  {
    std::ofstream old(file);
    old << "stale content that is longer than the new table\n";
  }
  CsvTable table({"n"});
  table.add_row({7LL});
  ASSERT_NO_THROW(table.write(file));
  EXPECT_EQ(read(file), "n\n7\n");
  EXPECT_EQ(entries(), (std::vector<std::filesystem::path>{"table.csv"}));
}

TEST_F(CsvTableFile, WriteIntoAMissingFolderThrows) {
  const CsvTable table({"n"});
  const std::filesystem::path file = folder_ / "missing" / "table.csv";
  EXPECT_THROW(table.write(file), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_TRUE(entries().empty());
}

}  // namespace
