#include "validation_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dmls::validation {

bool ValidationRow::within_tolerance() const {
  return std::isfinite(measured) && std::abs(measured - reference) <= tolerance;
}

bool ValidationRow::passed() const {
  return kind == RowKind::comparison || within_tolerance();
}

std::string ValidationRow::verdict() const {
  if (kind == RowKind::comparison) return within_tolerance() ? "agrees" : "differs";
  return within_tolerance() ? "pass" : "FAIL";
}

bool ValidationReport::passed() const {
  return !rows.empty() && std::all_of(rows.begin(), rows.end(),
                                      [](const ValidationRow& row) { return row.passed(); });
}

ValidationRow relative_row(std::string quantity, double measured, double reference, double fraction,
                           std::string unit, std::string note) {
  return {std::move(quantity), measured,       reference, fraction * std::abs(reference),
          std::move(unit),     std::move(note)};
}

ValidationRow interval_row(std::string quantity, double measured, double low, double high,
                           std::string unit, std::string note) {
  return {std::move(quantity), measured,        0.5 * (low + high),
          0.5 * (high - low),  std::move(unit), std::move(note)};
}

ValidationRow comparison_row(std::string quantity, const std::vector<double>& samples,
                             double reference, double tolerance, std::string unit,
                             std::string reference_text, std::string note) {
  ValidationRow row{std::move(quantity), NAN, reference, tolerance, std::move(unit),
                    std::move(note)};
  row.kind = RowKind::comparison;
  row.reference_text = std::move(reference_text);
  row.replicates = static_cast<int>(samples.size());
  if (samples.empty()) return row;
  double sum = 0.0;
  for (const double x : samples) sum += x;
  row.measured = sum / static_cast<double>(samples.size());
  double squares = 0.0;
  for (const double x : samples) squares += (x - row.measured) * (x - row.measured);
  row.spread =
      samples.size() > 1 ? std::sqrt(squares / static_cast<double>(samples.size() - 1)) : 0.0;
  return row;
}

std::string format_report(const ValidationReport& report) {
  std::size_t width = 8;
  for (const ValidationRow& row : report.rows) width = std::max(width, row.quantity.size());
  std::string text = fmt::format("{} ({:.1f} s)\n", report.name, report.seconds);
  text += fmt::format("  {:<{}}  {:>12}  {:>16}  {:>12}  {:>11}  {:<8} {}\n", "quantity", width,
                      "measured", "between beds", "reference", "tolerance", "unit", "verdict");
  for (const ValidationRow& row : report.rows) {
    std::string spread;
    if (row.replicates > 1) {
      spread = row.kind == RowKind::comparison
                   ? fmt::format("sd {:.3g} ({} beds)", row.spread, row.replicates)
                   : fmt::format("worst of {} beds", row.replicates);
    }
    const std::string reference =
        row.reference_text.empty() ? fmt::format("{:.6g}", row.reference) : row.reference_text;
    // A one-sided bound ("> 1", "< 0.999") says it all; an interval's half-width would mislead.
    const bool one_sided = !row.reference_text.empty() &&
                           (row.reference_text.front() == '<' || row.reference_text.front() == '>');
    const std::string tolerance = one_sided ? "-" : fmt::format("{:.3g}", row.tolerance);
    text += fmt::format("  {:<{}}  {:>12.6g}  {:>16}  {:>12}  {:>11}  {:<8} {}{}\n", row.quantity,
                        width, row.measured, spread, reference, tolerance, row.unit, row.verdict(),
                        row.note.empty() ? "" : "  (" + row.note + ")");
  }
  return text;
}

ComparisonCount count_comparisons(const std::vector<ValidationReport>& reports) {
  ComparisonCount count;
  for (const ValidationReport& report : reports) {
    for (const ValidationRow& row : report.rows) {
      if (row.kind != RowKind::comparison) continue;
      (row.within_tolerance() ? count.agree : count.differ) += 1;
    }
  }
  return count;
}

}  // namespace dmls::validation
