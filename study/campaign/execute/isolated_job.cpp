#include "isolated_job.hpp"

#include <fmt/format.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "campaign/execute/campaign_jobs.hpp"

namespace dmls::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kResultFile = "result.cbor";
constexpr const char* kActivityFile = "activity";

/// Replaces the scratch's activity file whole (written aside, then renamed over it), so the
/// parent never reads half a line.
void write_activity(const fs::path& scratch, const std::string& activity) {
  const fs::path aside = scratch / (std::string(kActivityFile) + ".new");
  std::ofstream(aside) << activity;
  std::error_code ignored;
  fs::rename(aside, scratch / kActivityFile, ignored);
}

fs::path make_scratch() {
  std::string pattern = (fs::temp_directory_path() / "dmls-job-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error(
        fmt::format("cannot create a scratch directory: {}", std::strerror(errno)));
  }
  return pattern;
}

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string read_activity(const fs::path& scratch) {
  const std::vector<std::uint8_t> bytes = read_bytes(scratch / kActivityFile);
  return {bytes.begin(), bytes.end()};
}

/// The child: runs the work, writes its result, and leaves without running the parent's exit
/// handlers (MPI's among them).
[[noreturn]] void run_child(const IsolatedWork& work, const fs::path& scratch, pid_t parent) {
  // A job outliving its rank would work for nobody: it dies with the parent (Linux).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(4);
  int code = 0;
  try {
    json result;
    try {
      result = work(scratch / "files",
                    [&scratch](const std::string& activity) { write_activity(scratch, activity); });
    } catch (const std::exception& e) {
      result = {{"error", describe_error(e)}};
    }
    const std::vector<std::uint8_t> bytes = json::to_cbor(result);
    std::ofstream out(scratch / kResultFile, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    code = out ? 0 : 3;
  } catch (...) {
    code = 3;
  }
  _exit(code);
}

std::string death_of(int status) {
  if (WIFSIGNALED(status)) {
    return fmt::format("its process was killed by signal {} ({})", WTERMSIG(status),
                       strsignal(WTERMSIG(status)));
  }
  return fmt::format("its process exited with status {} before writing its result",
                     WEXITSTATUS(status));
}

IsolatedOutcome collect(const fs::path& scratch, int status) {
  IsolatedOutcome outcome;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(scratch / kResultFile)) {
    outcome.lost = true;
    outcome.reason = death_of(status);
    return outcome;
  }
  outcome.result = json::from_cbor(read_bytes(scratch / kResultFile));
  const fs::path files = scratch / "files";
  if (!fs::exists(files)) return outcome;
  for (const auto& entry : fs::recursive_directory_iterator(files)) {
    if (!entry.is_regular_file()) continue;
    outcome.files.push_back({{"path", fs::relative(entry.path(), files).string()},
                             {"bytes", json::binary(read_bytes(entry.path()))}});
  }
  return outcome;
}

/// Waits for `child` to end and returns its status, calling `waiting` at its interval meanwhile.
int wait_for(pid_t child, const fs::path& scratch, const WhileWaiting& waiting) {
  // Polling keeps the parent single-threaded (MPI is initialised without thread support); the
  // poll period bounds the delay a finished job waits to be collected.
  constexpr auto kPoll = std::chrono::milliseconds(10);
  auto next_call = std::chrono::steady_clock::now() + waiting.interval;
  int status = 0;
  for (;;) {
    const pid_t ended = waitpid(child, &status, waiting.call ? WNOHANG : 0);
    if (ended == child) return status;
    if (ended < 0 && errno != EINTR) {
      throw std::runtime_error(
          fmt::format("cannot wait for a job process: {}", std::strerror(errno)));
    }
    if (ended == 0) {
      std::this_thread::sleep_for(kPoll);
      if (std::chrono::steady_clock::now() >= next_call) {
        waiting.call(read_activity(scratch));
        next_call = std::chrono::steady_clock::now() + waiting.interval;
      }
    }
  }
}

}  // namespace

IsolatedOutcome run_isolated(const IsolatedWork& work, const WhileWaiting& waiting) {
  const fs::path scratch = make_scratch();
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    fs::remove_all(scratch);
    throw std::runtime_error(fmt::format("cannot fork a job process: {}", std::strerror(errno)));
  }
  if (child == 0) run_child(work, scratch, parent);
  IsolatedOutcome outcome = collect(scratch, wait_for(child, scratch, waiting));
  fs::remove_all(scratch);
  return outcome;
}

}  // namespace dmls::campaign
