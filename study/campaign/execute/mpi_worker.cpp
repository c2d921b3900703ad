#include "mpi_worker.hpp"

#include <omp.h>

#include <chrono>

#include "campaign/execute/campaign_jobs.hpp"
#include "campaign/execute/isolated_job.hpp"
#include "campaign/execute/mpi_messages.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A job's work in its child process: a bed (saved as the store saves one) or a point.
json run_job(const config::Config& campaign, const fs::path& store_directory, int threads,
             const std::string& kind, const Job& job, const fs::path& files,
             const JobActivity& activity) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> log;
  const auto progress = [&log](const std::string& line) { log.push_back(line); };
  const config::Config point = job_config(campaign, job);
  json result;
  if (kind == "bed") {
    const simulation::BedStart bed = make_job_bed(point, files, threads, progress);
    save_bed_files(files, bed);
    result["particles"] = bed.particles.size();
  } else {
    const std::optional<simulation::BedStart> bed =
        load_bed_files(bed_directory_in(store_directory, job.bed));
    if (!bed) throw std::runtime_error("bed " + job.bed + " is not in the store");
    omp_set_num_threads(threads);
    result["record"] = record_json(run_job_point(point, job, files, *bed, progress, activity));
  }
  result["log"] = log;
  result["seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

void serve_campaign_jobs(const config::Config& campaign, const fs::path& store_directory,
                         int threads) {
  for (mpi::Message message = mpi::receive(0); message.tag == mpi::kJob;
       message = mpi::receive(0)) {
    const json& body = message.body;
    const Job job{body.at("id"), body.at("factors"), body.at("bed"), body.at("replicate")};
    const std::string kind = body.at("kind");
    const WhileWaiting heartbeat{kHeartbeatInterval, [](const std::string& activity) {
                                   mpi::send({{"activity", activity}}, 0, mpi::kHeartbeat);
                                 }};
    IsolatedOutcome outcome = run_isolated(
        [&](const fs::path& files, const JobActivity& activity) {
          return run_job(campaign, store_directory, threads, kind, job, files, activity);
        },
        heartbeat);
    mpi::send({{"lost", outcome.lost},
               {"reason", outcome.reason},
               {"result", std::move(outcome.result)},
               {"files", std::move(outcome.files)}},
              0, mpi::kResult);
  }
}

}  // namespace dmls::campaign
