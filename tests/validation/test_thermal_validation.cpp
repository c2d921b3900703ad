// The thermal validation cases at reduced size: every row within its tolerance. These are the
// cases `dmls-study validate` runs; the full-size results are recorded in docs/validation.md.

#include <gtest/gtest.h>

#include <algorithm>

#include "validation/validation_case.hpp"

namespace dmls::validation {
namespace {

class ThermalValidation : public ::testing::TestWithParam<std::string> {};

TEST_P(ThermalValidation, EveryRowWithinTolerance) {
  const ValidationCase* c = find_validation_case(GetParam());
  ASSERT_NE(c, nullptr) << GetParam();
  const ValidationReport report = c->run(Size::reduced);
  EXPECT_FALSE(report.rows.empty());
  EXPECT_TRUE(report.passed()) << format_report(report);
}

INSTANTIATE_TEST_SUITE_P(Cases, ThermalValidation,
                         ::testing::Values("sphere-pair-conduction", "slab-conduction"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace dmls::validation
