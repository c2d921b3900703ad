#pragma once
// Validation cases: simulations whose results are compared with theory or experiment.
//
// A case runs at reduced size (fast enough for the test suite) or at full size
// (`dmls-study validate --full`) and returns rows of quantity, measured value, reference value and
// tolerance. The same functions back `dmls-study validate NAME` and the validation tests, so
// what CI checks is exactly what a user can rerun.

#include <functional>
#include <string>
#include <vector>

namespace dmls::validation {

enum class Size { reduced, full };

/// What a row is. A check holds the model to what must be true (a conservation law, an analytic
/// solution, a direction the physics forces): a check out of tolerance fails `validate`. A
/// comparison sets the model beside a published result it may not reproduce (the reference
/// model's numbers): it is shown as "agrees" or "differs" within its stated tolerance and
/// counted, and a "differs" does not fail `validate` — it is a finding, not a defect.
enum class RowKind { check, comparison };

struct ValidationRow {
  std::string quantity;
  double measured = 0.0;  ///< over replicate beds: their mean
  double reference = 0.0;
  double tolerance = 0.0;  ///< allowed |measured - reference|, absolute, in `unit`
  std::string unit;
  std::string note;  ///< where the reference comes from
  RowKind kind = RowKind::check;
  double spread = 0.0;  ///< standard deviation of `measured` between replicate beds
  int replicates = 1;   ///< beds `measured` is the mean of (1: no spread known)
  std::string reference_text =
      {};  ///< the reference as published, when not a number ("equal", "> 1")

  /// |measured - reference| <= tolerance, measured finite.
  bool within_tolerance() const;
  /// A check within tolerance; a comparison always (its verdict says whether it agrees).
  bool passed() const;
  /// "pass" or "FAIL" for a check, "agrees" or "differs" for a comparison.
  std::string verdict() const;
};

struct ValidationReport {
  std::string name;
  std::vector<ValidationRow> rows;
  double seconds = 0.0;
  bool passed() const;
};

struct ValidationCase {
  std::string name;
  std::string description;
  std::function<ValidationReport(Size)> run;
};

/// Every case, in the order `dmls-study validate` runs them.
const std::vector<ValidationCase>& validation_cases();
const ValidationCase* find_validation_case(const std::string& name);

/// A row with a tolerance relative to the reference: |measured - reference| <= fraction
/// |reference|.
ValidationRow relative_row(std::string quantity, double measured, double reference, double fraction,
                           std::string unit, std::string note);
/// The upper bound of an interval that has none ("> 1"): large beside any ratio a case reports.
inline constexpr double kUnbounded = 1e9;

/// A row that passes when `measured` lies in [low, high]; reference is the interval's middle.
ValidationRow interval_row(std::string quantity, double measured, double low, double high,
                           std::string unit, std::string note);
/// A comparison with a published number: the mean and spread of `samples` (one per replicate
/// bed) beside `reference`, agreeing when the mean lies within `tolerance` of it.
ValidationRow comparison_row(std::string quantity, const std::vector<double>& samples,
                             double reference, double tolerance, std::string unit,
                             std::string reference_text, std::string note);

/// The table `dmls-study validate` prints for one report.
std::string format_report(const ValidationReport& report);

/// How many comparisons of `reports` agree and differ (RowKind::comparison).
struct ComparisonCount {
  int agree = 0;
  int differ = 0;
};
ComparisonCount count_comparisons(const std::vector<ValidationReport>& reports);

}  // namespace dmls::validation
