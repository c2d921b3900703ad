#pragma once
// Runs a campaign: its beds, then its points, into its store; resumes where a previous run
// stopped.
//
// The runner decides what runs — the beds the store lacks, the pending points, the points the
// analysis adds — and a PointExecutor runs it: on a thread pool in this process
// (ThreadedExecutor) or on MPI ranks (MpiExecutor). The runner's thread writes every record and
// rebuilds the tables and campaign.h5 after every batch of finished points. A point that fails
// is recorded with its message and the campaign goes on. With a slice (--points), only those
// design points run and the analysis waits for the merged store (store_merge.hpp).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "campaign/execute/point_executor.hpp"
#include "campaign/execute/point_slice.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/store/campaign_store.hpp"
#include "config/config.hpp"

namespace dmls::campaign {

struct RunOptions {
  std::filesystem::path directory;
  int threads = 1;
  bool restart = false;
  bool dry_run = false;
  bool terminal = false;             ///< draw a progress line instead of plain log lines
  std::optional<PointSlice> points;  ///< run only these design points, and no analysis
  /// Called once the campaign is accepted — its plan, slice, analysis settings, design size and
  /// store directory — and before anything is written (the CLI starts campaign.log there), so
  /// that a refused campaign leaves the file system as it was.
  std::function<void()> accepted{};
};

struct CampaignOutcome {
  int points = 0;
  int done = 0;
  int failed = 0;
  int reused = 0;  ///< finished in an earlier run
  int beds_made = 0;
};

/// The plan of the campaign in `directory`: the campaign file's design, extended by the points
/// already stored there when the file asks for more samples of the same design.
Plan plan_for(const config::Config& config, const std::filesystem::path& directory);

/// Runs (or, with dry_run, describes) the campaign on `executor`. Throws StoreMismatch,
/// config::InputError or BadPointSlice before anything runs when the campaign cannot be run
/// there.
CampaignOutcome run_campaign(const config::Config& config, const RunOptions& options,
                             PointExecutor& executor);

}  // namespace dmls::campaign
