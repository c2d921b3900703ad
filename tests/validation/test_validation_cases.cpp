// The validation cases at reduced size: every row within its tolerance. These are the cases
// `dmls-study validate` runs; the full-size results are recorded in docs/validation.md. (beverloo
// is left out: its reduced size takes 7 minutes on two threads, see docs/validation.md.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "validation/validation_case.hpp"

namespace dmls::validation {
namespace {

class Validation : public ::testing::TestWithParam<std::string> {};

TEST_P(Validation, EveryRowWithinTolerance) {
  const ValidationCase* c = find_validation_case(GetParam());
  ASSERT_NE(c, nullptr) << GetParam();
  const ValidationReport report = c->run(Size::reduced);
  EXPECT_FALSE(report.rows.empty());
  EXPECT_TRUE(report.passed()) << format_report(report);
}

INSTANTIATE_TEST_SUITE_P(Cases, Validation,
                         ::testing::Values("restitution", "contact-duration", "oblique-impact",
                                           "energy-conservation", "packing", "repose", "hopper",
                                           "hopper-pyramid", "sphere-pair-conduction",
                                           "slab-conduction", "gas-gap-pair", "powder-conductivity",
                                           "energy-balance", "rosenthal"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(ValidationRow, ToleranceDecidesTheVerdict) {
  EXPECT_TRUE(relative_row("q", 1.009, 1.0, 0.01, "1", "").passed());
  EXPECT_FALSE(relative_row("q", 1.011, 1.0, 0.01, "1", "").passed());
  EXPECT_TRUE(interval_row("q", 5.5, 5.0, 6.5, "1", "").passed());
  EXPECT_FALSE(interval_row("q", 4.9, 5.0, 6.5, "1", "").passed());
  EXPECT_FALSE(
      relative_row("q", std::numeric_limits<double>::quiet_NaN(), 1.0, 0.5, "1", "").passed());
  EXPECT_FALSE(ValidationReport{}.passed()) << "a report without rows proves nothing";
}

TEST(ValidationRow, AComparisonThatDiffersIsShownAndCountedButFailsNothing) {
  const ValidationRow agrees = comparison_row("T", {380.0, 384.0, 382.0}, 383.0, 5.0, "K", "", "");
  EXPECT_DOUBLE_EQ(agrees.measured, 382.0);
  EXPECT_DOUBLE_EQ(agrees.spread, 2.0);  // sample standard deviation of 380, 384, 382
  EXPECT_EQ(agrees.replicates, 3);
  EXPECT_EQ(agrees.verdict(), "agrees");
  const ValidationRow differs = comparison_row("T", {370.0, 374.0}, 358.0, 5.0, "K", "", "");
  EXPECT_EQ(differs.verdict(), "differs");
  EXPECT_TRUE(differs.passed()) << "a finding, not a failure";
  const ValidationRow check = relative_row("q", 1.2, 1.0, 0.1, "1", "");
  EXPECT_EQ(check.verdict(), "FAIL");
  const ValidationReport report{"r", {agrees, differs, check}, 0.0};
  EXPECT_FALSE(report.passed()) << "the failed check fails the report";
  const ComparisonCount count = count_comparisons({report});
  EXPECT_EQ(count.agree, 1);
  EXPECT_EQ(count.differ, 1);
  const std::string table = format_report(report);
  EXPECT_NE(table.find("differs"), std::string::npos) << table;
  EXPECT_NE(table.find("sd 2 (3 beds)"), std::string::npos) << table;
}

class PaperStudy : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperStudy, ChecksWhatThePhysicsForcesAndComparesOverThreeBeds) {
  // Every bed must obey the checks (the validation cases above, for the reference's studies);
  // the comparisons carry the spread between the beds.
  const ValidationReport report = find_validation_case(GetParam())->run(Size::reduced);
  EXPECT_TRUE(report.passed()) << format_report(report);
  int checks = 0, comparisons = 0;
  for (const ValidationRow& row : report.rows) {
    EXPECT_EQ(row.replicates, 3) << row.quantity;
    if (row.kind == RowKind::check) {
      ++checks;
      continue;
    }
    ++comparisons;
    EXPECT_TRUE(std::isfinite(row.measured)) << row.quantity;
    EXPECT_GT(row.spread, 0.0) << row.quantity << ": three beds poured alike give the same value";
  }
  EXPECT_GE(checks, 1);
  EXPECT_GE(comparisons, 1);
}

INSTANTIATE_TEST_SUITE_P(Cases, PaperStudy,
                         ::testing::Values("paper-power", "paper-speed", "paper-hatch"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace dmls::validation
