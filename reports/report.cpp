#include "report.hpp"

#include <fmt/format.h>

#include "reports/calibration_report.hpp"
#include "reports/campaign_report.hpp"
#include "reports/simulation_report.hpp"

namespace dmls::reports {

ReportOutcome write_report(const std::filesystem::path& directory, const ReportOptions& options) {
  if (!std::filesystem::is_directory(directory)) {
    throw ReportError(fmt::format("{}: no such directory", directory.string()));
  }
  if (std::filesystem::exists(directory / "manifest.json")) {
    return write_campaign_report(directory, options);
  }
  if (std::filesystem::exists(directory / "calibration.json")) {
    return write_calibration_report(directory, options);
  }
  if (std::filesystem::exists(directory / "summary.json")) {
    return write_simulation_report(directory, options);
  }
  throw ReportError(fmt::format(
      "{}: neither a campaign store (manifest.json), a calibration (calibration.json) nor a "
      "simulation's output (summary.json)",
      directory.string()));
}

}  // namespace dmls::reports
