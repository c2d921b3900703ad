#pragma once
// The work of one job, the same whichever executor runs it: the input of a point from its factor
// values, making a bed, running a point on its bed into a directory.

#include <filesystem>
#include <string>
#include <vector>

#include "campaign/execute/point_executor.hpp"
#include "campaign/plan/campaign_plan.hpp"
#include "campaign/store/campaign_store.hpp"
#include "config/config.hpp"
#include "simulation/run_simulation.hpp"

namespace dmls::campaign {

/// The campaign's input with the job's factors, and its replicate's seed and scan placement, set.
config::Config job_config(const config::Config& campaign, const Job& job);

/// The message of a failure; an input error lists its diagnostics.
std::string describe_error(const std::exception& error);

/// Makes the bed of `job` with `threads` threads; stage lines go to `progress`.
simulation::BedStart make_job_bed(const config::Config& point,
                                  const std::filesystem::path& directory, int threads,
                                  const simulation::ProgressLine& progress);

/// The record of `job` failed with `error` (its responses NaN).
PointRecord failed_record(const Job& job, const std::string& error);

/// Runs the point of `job` on `bed` into `directory` (emptied first: what an interrupted attempt
/// left is discarded). A simulation that fails gives a failed record with its message.
PointRecord run_job_point(const config::Config& point, const Job& job,
                          const std::filesystem::path& directory, const simulation::BedStart& bed,
                          const simulation::ProgressLine& progress,
                          const simulation::StageStarting& starting = {});

}  // namespace dmls::campaign
