#pragma once
// Runs a campaign: its beds, then its points in parallel, into its store; resumes where a
// previous run stopped.
//
// The thread budget is shared: a bed (the mechanics of deposit and recoat, the expensive part)
// runs alone with every thread; then the points (thermal stages on a copy of their bed, seconds
// each) run concurrently, as many at a time as there are threads, each with its share of the
// threads for its own loops, so the cores are never oversubscribed. Each finished point writes
// its record; one thread rebuilds the tables and campaign.h5 after every point. A point that
// fails is recorded with its message and the campaign goes on.

#include <filesystem>
#include <string>

#include "campaign/campaign_plan.hpp"
#include "campaign/campaign_store.hpp"
#include "config/config.hpp"

namespace dmls::campaign {

struct RunOptions {
  std::filesystem::path directory;
  int threads = 1;
  bool restart = false;
  bool dry_run = false;
  bool terminal = false;  ///< draw a progress line instead of plain log lines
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

/// Runs (or, with dry_run, describes) the campaign. Throws StoreMismatch or config::InputError
/// before anything runs when the campaign cannot be run there.
CampaignOutcome run_campaign(const config::Config& config, const RunOptions& options);

}  // namespace dmls::campaign
