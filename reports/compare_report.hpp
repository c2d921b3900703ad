#pragma once
// `dmls-study compare DIR1 DIR2`: two campaign stores, or two simulations' output directories,
// side by side — the inputs that differ, then for campaigns the design, the optimum of each and
// the responses at the points both ran, for simulations the headline numbers of summary.json.
// Reads the directories only; A is the first, B the second, differences are B - A.

#include <filesystem>

#include "reports/comparison.hpp"

namespace dmls::reports {

/// What an output directory holds, as the comparison tells it.
enum class OutputKind {
  campaign,    ///< a campaign store (manifest.json)
  simulation,  ///< a simulation's output (summary.json), also a campaign's point directory
};

/// The kind of `directory`. Throws ReportError when it does not exist or is neither kind.
OutputKind output_kind(const std::filesystem::path& directory);

/// The comparison of `first` (A) and `second` (B). Throws ReportError when either is neither kind,
/// when one is a campaign and the other a simulation, or when a file the comparison needs is
/// missing or malformed.
Comparison compare_outputs(const std::filesystem::path& first, const std::filesystem::path& second);

}  // namespace dmls::reports
