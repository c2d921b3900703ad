#include "mpi_executor.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include "campaign/execute/campaign_jobs.hpp"
#include "campaign/execute/mpi_messages.hpp"
#include "campaign/plan/responses.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A job's second death is final.
constexpr int kMaximumTries = 2;

/// How long rank 0 waits for a message before it checks for silent ranks. It checks only when
/// no message is waiting, so time it spends writing a result never makes the heartbeats queued
/// meanwhile look late.
constexpr auto kQuietWait = std::chrono::milliseconds(200);

/// Writes the files a job sent back into `directory`, `last` (the file marking the directory
/// complete) after all the others.
void write_files(const fs::path& directory, const json& files, const std::string& last = "") {
  const auto write = [&](const json& file) {
    const fs::path target = directory / file.at("path").get<std::string>();
    fs::create_directories(target.parent_path());
    const auto& bytes = file.at("bytes").get_binary();
    std::ofstream out(target, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write the file", target.string()));
  };
  for (const json& file : files) {
    if (file.at("path") != last) write(file);
  }
  for (const json& file : files) {
    if (file.at("path") == last) write(file);
  }
}

}  // namespace

MpiExecutor::MpiExecutor(int ranks, std::chrono::seconds silence_limit)
    : ranks_(ranks), silence_limit_(silence_limit) {}

MpiExecutor::~MpiExecutor() {
  try {
    // A run that stopped on an error leaves jobs running; their results must be received before
    // the stop, or the workers would block in their send.
    while (!running_.empty()) {
      const std::optional<mpi::Message> message = mpi::receive_within(kQuietWait);
      if (!message) {
        drop_silent_ranks();
        continue;
      }
      last_heard_[message->source] = std::chrono::steady_clock::now();
      if (message->tag == mpi::kResult) running_.erase(message->source);
    }
    for (int rank = 1; rank < ranks_; ++rank) {
      if (!lost_ranks_.count(rank)) mpi::send(json(), rank, mpi::kStop);
    }
  } catch (const std::exception& e) {
    spdlog::error("stopping the worker ranks: {}", e.what());
  }
}

BedFailures MpiExecutor::make_beds(const CampaignStore& store, const std::vector<Job>& beds) {
  BedFailures failures;
  if (beds.empty()) return failures;
  spdlog::info("making {} bed(s) on {} worker rank(s)", beds.size(), ranks_ - 1);
  schedule("bed", beds, [&](const Job& job, const json& result, const json& files) {
    if (result.contains("error")) {
      failures.emplace(job.bed, result.at("error").get<std::string>());
      return;
    }
    for (const json& line : result.at("log")) {
      spdlog::info("  bed: {}", line.get<std::string>());
    }
    write_files(store.bed_directory(job.bed), files, kBedMarker);
    spdlog::info("bed {}: {} particles in {:.1f} s", job.bed, result.at("particles").get<long>(),
                 result.at("seconds").get<double>());
  });
  return failures;
}

void MpiExecutor::run_points(const CampaignStore& store, const std::vector<Job>& points,
                             const PointsFinished& finished, const PointsRunning& running) {
  if (points.empty()) return;
  spdlog::info("running {} points on {} worker rank(s)", points.size(), ranks_ - 1);
  schedule(
      "point", points,
      [&](const Job& job, const json& result, const json& files) {
        if (result.contains("error")) {
          finished({failed_record(job, result.at("error"))});
          return;
        }
        for (const json& line : result.at("log")) {
          spdlog::debug("{}: {}", describe(job.key()), line.get<std::string>());
        }
        fs::remove_all(store.point_directory(job.key()));
        write_files(store.point_directory(job.key()), files);
        finished({record_from_json(result.at("record"))});
      },
      running);
}

void MpiExecutor::dispatch(const std::string& kind, std::deque<Attempt>& queue) {
  for (int rank = 1; rank < ranks_ && !queue.empty(); ++rank) {
    if (running_.count(rank) || lost_ranks_.count(rank)) continue;
    Attempt attempt = std::move(queue.front());
    queue.pop_front();
    ++attempt.tries;
    mpi::send({{"kind", kind},
               {"id", attempt.job.id},
               {"replicate", attempt.job.replicate},
               {"factors", attempt.job.factors},
               {"bed", attempt.job.bed}},
              rank, mpi::kJob);
    running_.emplace(rank, std::move(attempt));
    last_heard_[rank] = std::chrono::steady_clock::now();
  }
}

void MpiExecutor::lost(const std::string& kind, const Attempt& attempt, int rank,
                       const std::string& reason, std::deque<Attempt>& queue,
                       const ResultHandler& handle) {
  const std::string what = kind == "bed" ? "bed " + attempt.job.bed : describe(attempt.job.key());
  if (attempt.tries < kMaximumTries) {
    spdlog::warn("{} on rank {}: {}; re-queued", what, rank, reason);
    queue.push_back(attempt);
    return;
  }
  const std::string error = fmt::format("{} twice, the last time on rank {}", reason, rank);
  handle(attempt.job, {{"error", error}}, json::array());
}

std::map<int, MpiExecutor::Attempt> MpiExecutor::drop_silent_ranks() {
  const auto now = std::chrono::steady_clock::now();
  std::map<int, Attempt> dropped;
  for (auto it = running_.begin(); it != running_.end();) {
    const int rank = it->first;
    if (now - last_heard_.at(rank) < silence_limit_) {
      ++it;
      continue;
    }
    dropped.emplace(rank, std::move(it->second));
    it = running_.erase(it);
    lost_ranks_.insert(rank);
    spdlog::error(
        "rank {} sent nothing for {} s while running a job: given up (its process or "
        "its node is gone)",
        rank, silence_limit_.count());
  }
  return dropped;
}

void MpiExecutor::give_up_silent_ranks(const std::string& kind, std::deque<Attempt>& queue,
                                       const ResultHandler& handle) {
  for (const auto& [rank, attempt] : drop_silent_ranks()) {
    lost(kind, attempt, rank, "its rank fell silent", queue, handle);
  }
  if (static_cast<int>(lost_ranks_.size()) == ranks_ - 1) {
    throw std::runtime_error("every worker rank is lost; run the same command again to resume");
  }
}

void MpiExecutor::tell_running(const PointsRunning& running) {
  const auto now = std::chrono::steady_clock::now();
  if (!running || now - told_running_ < std::chrono::seconds(1)) return;
  told_running_ = now;
  std::map<RecordKey, std::string> jobs;
  for (const auto& [rank, attempt] : running_) {
    const auto activity = activity_.find(rank);
    jobs[attempt.job.key()] = activity == activity_.end() ? "starting" : activity->second;
  }
  running(jobs);
}

void MpiExecutor::schedule(const std::string& kind, const std::vector<Job>& jobs,
                           const ResultHandler& handle, const PointsRunning& running) {
  std::deque<Attempt> queue;
  for (const Job& job : jobs) queue.push_back({job, 0});
  while (!queue.empty() || !running_.empty()) {
    dispatch(kind, queue);
    tell_running(running);
    const std::optional<mpi::Message> message = mpi::receive_within(kQuietWait);
    if (!message) {
      give_up_silent_ranks(kind, queue, handle);
      continue;
    }
    if (lost_ranks_.count(message->source)) {
      spdlog::warn("rank {} spoke after it was given up; its message is dropped", message->source);
      continue;
    }
    last_heard_[message->source] = std::chrono::steady_clock::now();
    if (message->tag == mpi::kHeartbeat) {
      const std::string activity = message->body.value("activity", "");
      if (!activity.empty()) activity_[message->source] = activity;
      continue;
    }
    activity_.erase(message->source);
    auto finished = running_.extract(message->source);
    const Attempt attempt = std::move(finished.mapped());
    const json& body = message->body;
    if (!body.at("lost")) {
      handle(attempt.job, body.at("result"), body.at("files"));
    } else {
      lost(kind, attempt, message->source, body.at("reason"), queue, handle);
    }
  }
}

}  // namespace dmls::campaign
