#include "campaign_jobs.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>

#include "campaign/plan/replicates.hpp"
#include "campaign/plan/responses.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;

config::Config job_config(const config::Config& campaign, const Job& job) {
  config::Config point = campaign;
  for (const auto& [key, value] : job.factors) point.set(key, value);
  apply_replicate(point, read_replicates(campaign), job.replicate);
  return point;
}

std::string describe_error(const std::exception& error) {
  if (const auto* input = dynamic_cast<const config::InputError*>(&error)) {
    std::string text;
    for (const config::Diagnostic& d : input->diagnostics()) {
      text += (text.empty() ? "" : "; ") + d.format();
    }
    return text;
  }
  return error.what();
}

simulation::BedStart make_job_bed(const config::Config& point, const fs::path& directory,
                                  int threads, const simulation::ProgressLine& progress) {
  omp_set_num_threads(threads);
  fs::remove_all(directory);  // what an interrupted attempt left (a half-written snapshot file)
  return simulation::make_bed(point, directory, progress);
}

PointRecord failed_record(const Job& job, const std::string& error) {
  PointRecord r;
  r.id = job.id;
  r.replicate = job.replicate;
  r.bed = job.bed;
  r.error = error;
  r.responses.assign(responses().size(), NAN);
  return r;
}

PointRecord run_job_point(const config::Config& point, const Job& job, const fs::path& directory,
                          const simulation::BedStart& bed, const simulation::ProgressLine& progress,
                          const simulation::StageStarting& starting) {
  const auto start = std::chrono::steady_clock::now();
  PointRecord r;
  r.id = job.id;
  r.replicate = job.replicate;
  r.bed = job.bed;
  try {
    fs::remove_all(directory);
    const simulation::SimulationResult result =
        simulation::run_simulation(point, directory, progress, bed, starting);
    r.responses = compute_responses(result);
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = describe_error(e);
    r.responses.assign(responses().size(), NAN);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace dmls::campaign
