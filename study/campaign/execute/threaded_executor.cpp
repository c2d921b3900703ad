#include "threaded_executor.hpp"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "campaign/execute/campaign_jobs.hpp"
#include "campaign/execute/interruption.hpp"
#include "campaign/execute/thread_sharing.hpp"

namespace dmls::campaign {

namespace {

/// Runs `work(k)` for every k < count on `sharing.workers` threads, each with its OpenMP thread
/// count set; the first exception a job throws is rethrown here once every worker has stopped
/// (the others finish the job they are on and take no more). Setting `stop` from elsewhere stops
/// the workers so too.
template <class Work>
void run_pool(std::size_t count, Sharing sharing, std::atomic<bool>& stop, Work&& work) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex mutex;
  std::vector<std::thread> pool;
  for (int w = 0; w < sharing.workers; ++w) {
    pool.emplace_back([&] {
      omp_set_num_threads(sharing.threads_each);
      // A stop signal lets the running jobs finish and starts no other.
      for (std::size_t k = next++; k < count && !stop && stop_signal() == 0; k = next++) {
        try {
          work(k);
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!failure) failure = std::current_exception();
          stop = true;
        }
      }
    });
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

ThreadedExecutor::ThreadedExecutor(const config::Config& campaign, int threads)
    : campaign_(campaign), threads_(std::max(1, threads)) {}

BedFailures ThreadedExecutor::make_beds(const CampaignStore& store, const std::vector<Job>& beds) {
  BedFailures failures;
  if (beds.empty()) return failures;
  const Sharing sharing = share(threads_, beds.size());
  spdlog::info("making {} bed(s): {} at a time, {} thread(s) each", beds.size(), sharing.workers,
               sharing.threads_each);
  std::mutex mutex;
  std::atomic<bool> stop{false};
  run_pool(beds.size(), sharing, stop, [&](std::size_t k) {
    const Job& job = beds[k];
    const std::string label = job.bed.substr(0, 8);
    spdlog::info("making bed {} (for {} and all that share it)", job.bed, describe(job.key()));
    const auto start = std::chrono::steady_clock::now();
    std::optional<simulation::BedStart> bed;
    try {
      bed = make_job_bed(
          job_config(campaign_, job), store.bed_directory(job.bed), sharing.threads_each,
          [&label](const std::string& line) { spdlog::info("  bed {}: {}", label, line); });
    } catch (const std::exception& e) {
      // The bed's own failure is its points' failure; the store's (below) ends the run.
      std::lock_guard lock(mutex);
      failures.emplace(job.bed, describe_error(e));
      return;
    }
    store.save_bed(job.bed, *bed);
    spdlog::info("bed {}: {} particles in {:.1f} s", job.bed, bed->particles.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::lock_guard lock(mutex);
    beds_.insert_or_assign(job.bed, std::move(*bed));
  });
  return failures;
}

void ThreadedExecutor::load_beds(const CampaignStore& store, const std::vector<Job>& points) {
  for (const Job& job : points) {
    if (beds_.count(job.bed)) continue;
    std::optional<simulation::BedStart> stored = store.load_bed(job.bed);
    if (!stored) throw std::logic_error(describe(job.key()) + ": bed not stored");
    beds_.emplace(job.bed, std::move(*stored));
  }
}

void ThreadedExecutor::run_points(const CampaignStore& store, const std::vector<Job>& points,
                                  const PointsFinished& finished, const PointsRunning& running) {
  if (points.empty()) return;
  load_beds(store, points);
  const Sharing sharing = share(threads_, points.size());
  spdlog::info("running {} simulations: {} at a time, {} thread(s) each", points.size(),
               sharing.workers, sharing.threads_each);
  std::mutex mutex;
  std::condition_variable ready;
  std::vector<PointRecord> done;
  std::map<RecordKey, std::string> stages;  ///< of the running simulations
  std::exception_ptr failure;
  std::atomic<bool> stop{false};
  bool pool_ended = false;  ///< every worker stopped (all jobs done, or a stop signal)
  std::thread pool([&] {
    try {
      run_pool(points.size(), sharing, stop, [&](std::size_t k) {
        const Job& job = points[k];
        const auto starting = [&, key = job.key()](const std::string& stage) {
          std::lock_guard lock(mutex);
          stages[key] = stage;
        };
        PointRecord r = run_job_point(
            job_config(campaign_, job), job, store.point_directory(job.key()), beds_.at(job.bed),
            [key = job.key()](const std::string& line) {
              spdlog::debug("{}: {}", describe(key), line);
            },
            starting);
        std::lock_guard lock(mutex);
        stages.erase(job.key());
        done.push_back(std::move(r));
        ready.notify_one();
      });
    } catch (...) {
      std::lock_guard lock(mutex);
      failure = std::current_exception();
    }
    std::lock_guard lock(mutex);
    pool_ended = true;
    ready.notify_one();
  });
  // The caller's thread hands the finished points on, so the runner writes from one thread.
  try {
    for (std::size_t seen = 0; seen < points.size();) {
      std::vector<PointRecord> batch;
      std::map<RecordKey, std::string> now_running;
      {
        std::unique_lock lock(mutex);
        ready.wait_for(lock, std::chrono::seconds(1),
                       [&] { return !done.empty() || failure || pool_ended; });
        if ((failure || pool_ended) && done.empty()) break;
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
  } catch (...) {
    // The store's write failed (a full disk, say): the workers must be stopped and joined
    // before the error leaves, or the program would abort with them still running.
    stop = true;
    pool.join();
    throw;
  }
  pool.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace dmls::campaign
