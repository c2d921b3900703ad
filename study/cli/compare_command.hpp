#pragma once
// `dmls-study compare DIR1 DIR2 [-o FILE]`: two campaign stores, or two simulations' output
// directories, side by side (reports/compare_report.hpp) — as text on standard output and as an
// HTML page.

#include <filesystem>

namespace dmls::cli {

/// Where the page goes without -o: the current directory, so that comparing never writes into
/// either store.
inline constexpr const char* kDefaultComparisonPage = "compare.html";

/// Prints the comparison of `first` and `second` and writes it to `page`. Returns kSuccess,
/// kBadInput when a directory is not an output directory or the two are of different kinds,
/// kRunFailed when the page cannot be written.
int compare_command(const std::filesystem::path& first, const std::filesystem::path& second,
                    const std::filesystem::path& page);

}  // namespace dmls::cli
