#include "engine/thread_governor.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

namespace dmls::engine {

ThreadGovernor::ThreadGovernor(int most, double others)
    : most_(std::max(1, most)), choice_(most_ > 1 && busy(others) ? 1 : most_), others_(others) {}

std::int64_t ThreadGovernor::chunk_steps() const {
  const double rate = last_rate_[threads() == most_ ? 1 : 0];
  if (!(rate > 0.0)) return kFewestSteps;
  return std::max<std::int64_t>(kFewestSteps, std::llround(rate * kChunkSeconds));
}

void ThreadGovernor::record(std::int64_t steps, double seconds, double others) {
  if (most_ == 1 || steps <= 0 || !(seconds > 0.0)) return;
  last_rate_[threads() == most_ ? 1 : 0] = static_cast<double>(steps) / seconds;
  phase_.steps += static_cast<double>(steps);
  phase_.seconds += seconds;
  if (threads() == 1) others_ += (others - others_) * std::min(1.0, seconds / kLoadMemory);
  if (!probing_) {
    if (phase_.seconds < wait_) return;
    if (choice_ == 1 && busy(others_)) {
      wait_ = std::clamp(2.0 * wait_, kShortestWait, kLongestWait);  // a probe lost unrun
      phase_ = {};
      return;
    }
    choice_rate_ = phase_.rate();
    probing_ = true;
  } else {
    if (phase_.seconds < kProbeSeconds) return;
    probing_ = false;
    const double margin = other() == 1 ? kMarginToOne : kMarginToTeam;
    if (phase_.rate() > margin * choice_rate_) {
      choice_ = other();
      wait_ = kShortestWait;
    } else {
      wait_ = std::clamp(2.0 * wait_, kShortestWait, kLongestWait);
    }
  }
  phase_ = {};
}

void run_governed(ThreadGovernor& governor, std::int64_t steps, bool timed,
                  const std::function<void(std::int64_t)>& run) {
  if (steps <= 0) return;
  const int most = omp_get_max_threads();
  if (most == 1) {
    run(steps);
    return;
  }
  if (governor.most() != most) {
    // The kernel's count of the moment: the competing programs of a busy machine are runnable
    // at every instant, a passing task rarely (no sleep between samples: a thread that sleeps on
    // a busy machine waits a time slice to run again).
    const double others = runnable_others();
    governor = ThreadGovernor(most, others);
  }
  struct Restore {
    int threads;
    ~Restore() { omp_set_num_threads(threads); }
  } restore{most};
  if (!timed || steps < ThreadGovernor::kFewestSteps) {
    omp_set_num_threads(governor.choice());
    run(steps);
    return;
  }
  while (steps > 0) {
    const std::int64_t chunk = std::min(steps, governor.chunk_steps());
    omp_set_num_threads(governor.threads());
    const double start = omp_get_wtime();
    run(chunk);
    const double seconds = omp_get_wtime() - start;
    governor.record(chunk, seconds, governor.threads() == 1 ? runnable_others() : 0.0);
    steps -= chunk;
  }
}

SetupThreads::SetupThreads(const ThreadGovernor& governor) {
  const int most = omp_get_max_threads();
  if (most == 1) return;
  const int threads = governor.most() == most ? governor.choice()
                                              : ThreadGovernor(most, runnable_others()).choice();
  if (threads == most) return;
  omp_set_num_threads(threads);
  restore_ = most;
}

void SetupThreads::end() {
  if (restore_ == 0) return;
  omp_set_num_threads(restore_);
  restore_ = 0;
}

double runnable_others() {
  std::ifstream stat("/proc/stat");
  std::string word;
  while (stat >> word) {
    if (word == "procs_running") {
      double running = 0.0;
      stat >> running;
      return std::max(0.0, running - 1.0);
    }
    stat.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0.0;
}

}  // namespace dmls::engine
