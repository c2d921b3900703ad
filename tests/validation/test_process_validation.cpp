// The laser and process validation cases at reduced size: every row within its tolerance.

#include <gtest/gtest.h>

#include <algorithm>

#include "validation/validation_case.hpp"

namespace dmls::validation {
namespace {

class ProcessValidation : public ::testing::TestWithParam<std::string> {};

TEST_P(ProcessValidation, EveryRowWithinTolerance) {
  const ValidationCase* c = find_validation_case(GetParam());
  ASSERT_NE(c, nullptr) << GetParam();
  const ValidationReport report = c->run(Size::reduced);
  EXPECT_FALSE(report.rows.empty());
  EXPECT_TRUE(report.passed()) << format_report(report);
}

INSTANTIATE_TEST_SUITE_P(Cases, ProcessValidation,
                         ::testing::Values("energy-balance", "rosenthal", "paper-power",
                                           "paper-speed", "paper-hatch"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace dmls::validation
