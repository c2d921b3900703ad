// Inputs are bounded before they are parsed (study/config/input_file.hpp): special files, files
// above the size limit, TOML nested deeper than the limit and files that set nothing are each
// refused with an InputError naming the limit, at its line and column where there is one, and
// the command line exits 2 for every one of them.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include "campaign/plan/study_schema.hpp"
#include "config/input_file.hpp"
#include "config/loader.hpp"
#include "support/executable.hpp"

namespace {

namespace fs = std::filesystem;
using dmls::config::InputError;

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: CTest runs the tests of this fixture side by side.
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / (std::string("dmls_input_file_") + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(folder_ / name) << text;
    return folder_ / name;
  }
  fs::path folder_;
};

/// The first diagnostic of loading `file`; fails the test when it loads.
dmls::config::Diagnostic refusal(const fs::path& file) {
  try {
    dmls::config::load_input(file, dmls::campaign::study_schema());
  } catch (const InputError& e) {
    return e.diagnostics().front();
  }
  ADD_FAILURE() << file << " was accepted";
  return {};
}

TEST_F(InputFile, SpecialFilesAreRefusedBeforeTheyAreRead) {
  const fs::path fifo = folder_ / "pipe.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const fs::path& file : {fs::path("/dev/zero"), fifo, folder_}) {
    EXPECT_NE(refusal(file).message.find("is not a regular file"), std::string::npos) << file;
  }
  EXPECT_NE(refusal(folder_ / "missing.toml").message.find("cannot read the file"),
            std::string::npos);
}

TEST_F(InputFile, AFileAboveTheSizeLimitIsRefusedUnlessTheLimitIsRaised) {
  const std::string big =
      "[laser]\npower = \"300 W\"\n" + std::string(dmls::config::kMaximumInputBytes, '#') + "\n";
  const fs::path file = write("big.toml", big);
  EXPECT_NE(refusal(file).message.find(fmt::format("more than the {} an input may hold",
                                                   dmls::config::kMaximumInputBytes)),
            std::string::npos);
  setenv("DMLS_MAX_INPUT_BYTES", std::to_string(2 * big.size()).c_str(), 1);
  EXPECT_NO_THROW(dmls::config::load_input(file, dmls::campaign::study_schema()));
  unsetenv("DMLS_MAX_INPUT_BYTES");
}

TEST_F(InputFile, NestingDeeperThanTheLimitIsRefusedAtItsPlace) {
  const int depth = 30000;  // deep enough to overflow the TOML parser's stack
  const std::string arrays = "a = " + std::string(depth, '[') + std::string(depth, ']') + "\n";
  std::string inline_tables = "a = ";
  for (int i = 0; i < depth; ++i) inline_tables += "{b = ";
  inline_tables += "1" + std::string(depth, '}') + "\n";
  std::string dotted = "[a";
  for (int i = 0; i < depth; ++i) dotted += ".a";
  dotted += "]\n";
  const int limit = dmls::config::kMaximumNesting;
  for (const auto& [name, text, column] :
       {std::tuple{"arrays", arrays, 4 + limit + 1}, std::tuple{"inline", inline_tables, 0},
        std::tuple{"dotted", dotted, 2 * (limit + 1) + 1}}) {
    const dmls::config::Diagnostic d = refusal(write(std::string(name) + ".toml", text));
    EXPECT_NE(d.message.find(fmt::format("nested more than {} levels", limit)), std::string::npos)
        << name;
    EXPECT_EQ(d.where.line, 1u) << name;
    if (column > 0) {
      EXPECT_EQ(d.where.column, static_cast<std::uint32_t>(column)) << name;
    }
  }
  // Strings and comments do not count, and a normal input passes.
  EXPECT_NO_THROW(dmls::config::check_toml_text(
      "s = \"" + std::string(200, '[') + "\" # " + std::string(200, '{') + "\nx = 1.5\n",
      "strings.toml"));
}

TEST_F(InputFile, NestingIsCountedThroughSpacedDotsAndStringsEndingInQuotes) {
  // Found while writing the fuzzing target (tests/fuzz/): TOML allows spaces around the dots of a
  // dotted key, and a multi-line string may end in one or two quotes of its own before its
  // closing three. Either used to hide a dotted key of 150,000 levels from the nesting check,
  // and the TOML parser's tables then overflowed the stack (SIGSEGV).
  const int depth = 150000;
  std::string spaced_key = "a";
  std::string spaced_header = "[a";
  for (int i = 0; i < depth; ++i) {
    spaced_key += " . a";
    spaced_header += " . a";
  }
  spaced_key += " = 1\n";
  spaced_header += "]\n";
  std::string after_quotes = "[laser]\npower = 100\nx = \"\"\"q\"\"\"\"\n[a";
  for (int i = 0; i < depth; ++i) after_quotes += ".a";
  after_quotes += "]\n";
  const int limit = dmls::config::kMaximumNesting;
  for (const auto& [name, text, line, column] :
       {std::tuple{"spaced-key", spaced_key, 1, 4 * (limit + 1) - 1},
        std::tuple{"spaced-header", spaced_header, 1, 4 * (limit + 1)},
        std::tuple{"after-quotes", after_quotes, 4, 2 * (limit + 1) + 1}}) {
    const dmls::config::Diagnostic d = refusal(write(std::string(name) + ".toml", text));
    EXPECT_NE(d.message.find(fmt::format("nested more than {} levels", limit)), std::string::npos)
        << name << ": " << d.message;
    EXPECT_EQ(d.where.line, static_cast<std::uint32_t>(line)) << name;
    EXPECT_EQ(d.where.column, static_cast<std::uint32_t>(column)) << name;
  }
  // Below the limit both are TOML like any other, and a string ending in quotes is one string.
  EXPECT_NO_THROW(dmls::config::check_toml_text("[laser]\npower . x . y = 1\n", "spaced.toml"));
  EXPECT_NO_THROW(dmls::config::check_toml_text(
      "s = \"\"\"a\"\"\"\"\"\nt = '''b''''' # " + std::string(200, '[') + "\n", "quotes.toml"));
  // Columns count the characters of a string before the place.
  try {
    dmls::config::check_toml_text("s = [\"abc\", " + std::string(limit, '['), "c.toml");
    ADD_FAILURE() << "nesting accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().front().where.column, static_cast<std::uint32_t>(12 + limit));
  }
}

TEST_F(InputFile, CharactersTheTomlParserCannotReadAreRefusedAtTheirPlace) {
  // Found by the fuzzing target (tests/fuzz/): toml++ 3.3 reaches undefined behaviour (its
  // "unreachable") when it asks whether most characters outside ASCII are whitespace, which it
  // does for one outside a string or comment (a typo such as "länge") and for the first one after
  // a line-ending backslash in a multi-line string (marzer/tomlplusplus#190, #295).
  for (const auto& [name, text, line, column] :
       {std::tuple{"key", std::string("[laser]\nl\xC3\xA4nge = 1\n"), 2, 2},
        std::tuple{"value", std::string("[laser]\npower = 1 \xE3\x80\x81\n"), 2, 11},
        // A quote within a word starts no string: the parser reads the word on.
        std::tuple{"in-a-word", std::string("[laser]\npower = 1\"\xD0\x92\"\n"), 2, 11},
        std::tuple{"after-backslash",
                   std::string("[campaign]\nname = \"\"\"a\\\n  \xC2\xA7\"\"\"\n"), 3, 3}}) {
    const dmls::config::Diagnostic d = refusal(write(std::string(name) + ".toml", text));
    EXPECT_NE(d.message.find("a character outside ASCII"), std::string::npos)
        << name << ": " << d.message;
    EXPECT_EQ(d.where.line, static_cast<std::uint32_t>(line)) << name;
    EXPECT_EQ(d.where.column, static_cast<std::uint32_t>(column)) << name;
  }
  // In strings and comments, and as a byte order mark, they are TOML like any other.
  const fs::path file = write("utf8.toml",
                              "\xEF\xBB\xBF# Gr\xC3\xB6\xC3\x9F"
                              "e\n[output]\ndirectory = \"Gr\xC3\xB6\xC3\x9F"
                              "e\"\n[laser]\npower = \"\"\"300 \\\n  W\"\"\"\n");
  EXPECT_NO_THROW(dmls::config::load_input(file, dmls::campaign::study_schema()));
}

TEST_F(InputFile, AFileThatSetsNothingIsRefused) {
  for (const std::string& text : {std::string(), std::string("# a comment only\n\n")}) {
    EXPECT_NE(refusal(write("empty.toml", text)).message.find("this file sets nothing"),
              std::string::npos);
  }
}

TEST_F(InputFile, ABedOfTenMillionParticlesIsRefusedAtItsLength) {
  // 1 m x 0.9 mm x 0.2 mm of 30 um powder: about 1e7 particles (it used to end in
  // std::bad_alloc, with no location).
  const fs::path file = write("huge.toml", "[bed]\nlength = \"1 m\"\n");
  const dmls::testing::Outcome result = dmls::testing::run_dmls(
      "simulate " + file.string() + " -o " + (folder_ / "out").string(), folder_);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("huge.toml:2:10: error: bed.length: a 1e+03 x 0.9 mm bed"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("more than the 5e+06 a run may hold"), std::string::npos) << result.err;
}

TEST_F(InputFile, TheCommandLineExitsWithTwoAndWritesNothing) {
  const std::string deep = "a = " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  for (const fs::path& file :
       {fs::path("/dev/zero"), write("empty.toml", ""), write("deep.toml", deep)}) {
    const fs::path out = folder_ / "out";
    const dmls::testing::Outcome result =
        dmls::testing::run_dmls(file.string() + " -o " + out.string(), folder_);
    EXPECT_EQ(result.exit_code, 2) << file << result.err;
    EXPECT_FALSE(fs::exists(out)) << file;
  }
}

}  // namespace
