#pragma once
// Runs one job in a child process, so that a job that crashes (a segfault, the kernel's OOM
// killer, kill -9) costs that job only and not the MPI rank running it — OpenMPI aborts the whole
// job when a rank dies (docs/scaling.md).
//
// The child is forked (no exec: it has the campaign's input already), works in a scratch
// directory of its own under the node's temporary directory, writes its result there and leaves
// with _exit, never touching MPI. The parent then reads the result and the files the job wrote.

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace dmls::campaign {

/// What a job left: its result and files, or why its process is gone.
struct IsolatedOutcome {
  bool lost = false;   ///< the process died before writing its result
  std::string reason;  ///< how it died, when lost
  nlohmann::json result;
  nlohmann::json files = nlohmann::json::array();  ///< [{"path": relative, "bytes": binary}]
};

/// Tells the parent what the job is doing now (e.g. its stage); the latest word counts.
using JobActivity = std::function<void(const std::string&)>;

/// The work of a job: writes its files under `files` and returns its result. An exception it
/// throws becomes a result {"error": message}.
using IsolatedWork =
    std::function<nlohmann::json(const std::filesystem::path& files, const JobActivity& activity)>;

/// Called by the parent about every `interval` while the child works (an MPI worker's
/// heartbeat), with the child's latest activity (empty before the first).
struct WhileWaiting {
  std::chrono::milliseconds interval{1000};
  std::function<void(const std::string& activity)> call;
};

/// Runs `work` in a child process and collects what it left; the scratch directory is removed.
IsolatedOutcome run_isolated(const IsolatedWork& work, const WhileWaiting& waiting = {});

}  // namespace dmls::campaign
