#include "engine/thread_governor.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace dmls::engine {

ThreadGovernor::ThreadGovernor(int most) : most_(std::max(1, most)), choice_(most_) {}

std::int64_t ThreadGovernor::chunk_steps() const {
  const double rate = last_rate_[threads() == most_ ? 1 : 0];
  if (!(rate > 0.0)) return kFewestSteps;
  return std::max<std::int64_t>(kFewestSteps, std::llround(rate * kChunkSeconds));
}

void ThreadGovernor::record(std::int64_t steps, double seconds) {
  if (most_ == 1 || steps <= 0 || !(seconds > 0.0)) return;
  last_rate_[threads() == most_ ? 1 : 0] = static_cast<double>(steps) / seconds;
  phase_.steps += static_cast<double>(steps);
  phase_.seconds += seconds;
  if (!probing_) {
    if (phase_.seconds < wait_) return;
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
  if (governor.most() != most) governor = ThreadGovernor(most);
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
    governor.record(chunk, omp_get_wtime() - start);
    steps -= chunk;
  }
}

}  // namespace dmls::engine
