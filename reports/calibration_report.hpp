#pragma once
// The report of a calibration (`dmls-study calibrate`): its answer, the fitted parameters with
// their intervals, every row measured against predicted and verified, and three plots — the
// parity of predicted and measured values (in each row's uncertainty), the posterior marginals
// and the pairs of parameters — from calibration.json and posterior.csv alone.

#include <filesystem>

#include "reports/report.hpp"

namespace dmls::reports {

/// Writes report.html and plots/ into the calibration's directory. Throws ReportError when
/// calibration.json is missing or not of the calibration's format.
ReportOutcome write_calibration_report(const std::filesystem::path& directory,
                                       const ReportOptions& options);

}  // namespace dmls::reports
