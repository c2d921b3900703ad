#include "threaded_executor.hpp"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

#include "campaign/campaign_jobs.hpp"

namespace dmls::campaign {

ThreadedExecutor::ThreadedExecutor(const config::Config& campaign, int threads)
    : campaign_(campaign), threads_(std::max(1, threads)) {}

void ThreadedExecutor::make_beds(const CampaignStore& store, const std::vector<Job>& beds) {
  for (const Job& job : beds) {
    spdlog::info("making bed {} (for point {} and all that share it) on {} threads", job.bed,
                 job.id, threads_);
    const auto start = std::chrono::steady_clock::now();
    simulation::BedStart bed =
        make_job_bed(job_config(campaign_, job), store.bed_directory(job.bed), threads_,
                     [](const std::string& line) { spdlog::info("  bed: {}", line); });
    store.save_bed(job.bed, bed);
    spdlog::info("bed {}: {} particles in {:.1f} s", job.bed, bed.particles.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    beds_.insert_or_assign(job.bed, std::move(bed));
  }
}

void ThreadedExecutor::load_beds(const CampaignStore& store, const std::vector<Job>& points) {
  for (const Job& job : points) {
    if (beds_.count(job.bed)) continue;
    std::optional<simulation::BedStart> stored = store.load_bed(job.bed);
    if (!stored) throw std::logic_error("point " + std::to_string(job.id) + ": bed not stored");
    beds_.emplace(job.bed, std::move(*stored));
  }
}

void ThreadedExecutor::run_points(const CampaignStore& store, const std::vector<Job>& points,
                                  const PointsFinished& finished, const PointsRunning& running) {
  if (points.empty()) return;
  load_beds(store, points);
  const int workers = std::max(1, std::min(threads_, static_cast<int>(points.size())));
  const int threads_each = std::max(1, threads_ / workers);
  spdlog::info("running {} points: {} at a time, {} thread(s) each", points.size(), workers,
               threads_each);
  std::mutex mutex;
  std::condition_variable ready;
  std::vector<PointRecord> done;
  std::map<int, std::string> stages;  ///< of the running points
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&, threads_each] {
      omp_set_num_threads(threads_each);
      for (std::size_t k = next++; k < points.size(); k = next++) {
        const Job& job = points[k];
        const auto starting = [&, id = job.id](const std::string& stage) {
          std::lock_guard lock(mutex);
          stages[id] = stage;
        };
        PointRecord r = run_job_point(
            job_config(campaign_, job), job, store.point_directory(job.id), beds_.at(job.bed),
            [id = job.id](const std::string& line) { spdlog::debug("point {}: {}", id, line); },
            starting);
        std::lock_guard lock(mutex);
        stages.erase(job.id);
        done.push_back(std::move(r));
        ready.notify_one();
      }
    });
  }
  // The caller's thread hands the finished points on, so the runner writes from one thread.
  for (std::size_t seen = 0; seen < points.size();) {
    std::vector<PointRecord> batch;
    std::map<int, std::string> now_running;
    {
      std::unique_lock lock(mutex);
      ready.wait_for(lock, std::chrono::seconds(1), [&] { return !done.empty(); });
      batch.swap(done);
      now_running = stages;
    }
    if (batch.empty()) {
      if (running) running(now_running);
      continue;
    }
    seen += batch.size();
    finished(std::move(batch));
  }
  for (std::thread& t : pool) t.join();
}

}  // namespace dmls::campaign
