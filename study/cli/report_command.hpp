#pragma once
// `dmls-study report DIR`, and the report written when `simulate` or a campaign run ends: writes
// the report of an output directory (reports/report.hpp), logs what it wrote and which plots it
// skipped, and ends with the campaign's answer (reports/answer.hpp) when it has an optimum.

#include <filesystem>

namespace dmls::cli {

/// Returns kSuccess, kBadInput when `directory` is not an output directory, kRunFailed when the
/// report could not be written.
int write_report_logged(const std::filesystem::path& directory);

}  // namespace dmls::cli
