#pragma once
// The loop of an MPI worker rank (rank > 0) of a campaign: receive a job from rank 0, run it in a
// child process (isolated_job.hpp), send back its result and files, until rank 0 says stop.
// While a job runs the rank sends rank 0 a heartbeat every kHeartbeatInterval.

#include <chrono>
#include <filesystem>

#include "config/config.hpp"

namespace dmls::campaign {

inline constexpr std::chrono::milliseconds kHeartbeatInterval{1000};

/// Serves jobs of the campaign whose store is `store_directory` (read for its beds only), each
/// with `threads` OpenMP threads.
void serve_campaign_jobs(const config::Config& campaign,
                         const std::filesystem::path& store_directory, int threads);

}  // namespace dmls::campaign
