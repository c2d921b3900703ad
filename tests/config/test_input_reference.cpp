// docs/input-reference.md is generated from the schema; it must not drift from the program.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "campaign/plan/study_schema.hpp"
#include "config/listing.hpp"

namespace dmls::config {
namespace {

TEST(InputReference, CommittedReferenceIsUpToDate) {
  const std::string path = std::string(DMLS_SOURCE_DIR) + "/docs/input-reference.md";
  std::ifstream file(path, std::ios::binary);
  ASSERT_TRUE(file) << "missing " << path;
  std::ostringstream committed;
  committed << file.rdbuf();
  EXPECT_EQ(committed.str(), input_reference_markdown(dmls::campaign::study_schema()))
      << path << " is out of date; regenerate it with\n"
      << "  ./build/study/dmls-study reference -o docs/input-reference.md";
}

TEST(InputReference, ListsEverySectionAndKey) {
  const std::string text = input_reference_markdown(dmls::campaign::study_schema());
  for (const Section& section : dmls::campaign::study_schema().sections()) {
    EXPECT_NE(text.find(section.name), std::string::npos) << section.name;
  }
  for (const KeySpec& key : dmls::campaign::study_schema().keys()) {
    EXPECT_NE(text.find("| `" + key.leaf() + "` |"), std::string::npos) << key.name;
  }
}

}  // namespace
}  // namespace dmls::config
