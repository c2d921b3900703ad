#include "engine/thread_governor.hpp"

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
    if (phase_.rate() > kMargin * choice_rate_) {
      choice_ = other();
      wait_ = kShortestWait;
    } else {
      wait_ = std::clamp(2.0 * wait_, kShortestWait, kLongestWait);
    }
  }
  phase_ = {};
}

}  // namespace dmls::engine
