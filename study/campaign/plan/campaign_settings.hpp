#pragma once
// A campaign's own settings: its name, description and seed, what its report makes, and where
// its store lives, resolved once from [campaign], [report] and output.directory.
//
// The design, the replicate beds, the optimiser and the sensitivity indices draw on the same
// seed, the plan and the command line on the same name, and the store records the description
// and the report's switches for the reports to act on. Each read these keys itself before, and
// the command line and the plan each had their own fallback for an unnamed campaign; what they
// mean is decided here and nowhere else (the schema holds the defaults).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "config/config.hpp"

namespace dmls::campaign {

/// What `dmls-study report` and a finished campaign make: report.html, plots/ and paraview/.
struct ReportSwitches {
  bool html = false;
  bool plots = false;
  bool paraview = false;
};

struct CampaignSettings {
  std::string name{};         ///< campaign.name, else the campaign file's name without extension
  std::string description{};  ///< campaign.description; empty when unset
  std::uint64_t seed = 0;     ///< campaign.seed
  ReportSwitches report{};
  /// output.directory, resolved by the loader against the campaign file's folder.
  std::optional<std::filesystem::path> directory{};

  /// Where the store lives: `command_line` (-o) when given, else output.directory, else
  /// out/<name>.
  std::filesystem::path store(const std::filesystem::path& command_line) const;
};

/// The settings of a loaded campaign.
CampaignSettings campaign_settings(const config::Config& config);

}  // namespace dmls::campaign
