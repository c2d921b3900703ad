#pragma once
// The Slurm scripts of a campaign (`dmls-study slurm campaign.toml`): a job array whose tasks run
// slices of the design points (`--points`) into partial stores, and a merge job that waits for
// all of them, merges the partial stores and runs the campaign once more — the points no task
// finished, then the surrogates, refinement and verification.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dmls::campaign {

struct SlurmCampaign {
  std::filesystem::path executable;     ///< dmls-study, absolute
  std::filesystem::path campaign_file;  ///< absolute
  std::filesystem::path directory;      ///< the campaign's store, absolute
  std::string name;                     ///< the campaign's name, for the job names
  int points = 0;                       ///< design points
  int points_per_task = 4;
  int threads = 4;  ///< --cpus-per-task, and the threads of each task
};

/// The scripts by file name: points.sbatch, merge.sbatch and submit.sh (which submits the array,
/// then the merge job with a dependency on it).
std::vector<std::pair<std::string, std::string>> slurm_scripts(const SlurmCampaign& campaign);

}  // namespace dmls::campaign
