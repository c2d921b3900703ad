#pragma once
// The report of an output directory: `dmls-study report DIR`, and what a campaign run and
// `dmls-study simulate` write when they end. A campaign store (manifest.json) gets the campaign
// report, a simulation's directory (summary.json) the simulation report; both are rebuilt from
// the files alone, so rebuilding gives the same report.html.

#include <filesystem>
#include <string>
#include <vector>

#include "reports/gnuplot.hpp"
#include "reports/report_error.hpp"

namespace dmls::reports {

struct ReportOptions {
  std::string software_version;  ///< "dmls-study 0.1.0", shown in the report
  GnuplotProgram gnuplot;        ///< usually find_gnuplot()
};

struct ReportOutcome {
  std::filesystem::path html;              ///< empty when the campaign asked for none
  std::vector<std::string> skipped_plots;  ///< plots without a picture, each with the reason
  std::vector<std::string> notes;          ///< inputs that were missing or unreadable
};

/// Writes the report of `directory`. Throws ReportError when it is neither a campaign store nor
/// a simulation's output.
ReportOutcome write_report(const std::filesystem::path& directory, const ReportOptions& options);

}  // namespace dmls::reports
