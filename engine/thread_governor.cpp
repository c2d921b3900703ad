#include "engine/thread_governor.hpp"

#include <algorithm>
#include <cmath>

namespace dmls::engine {

ThreadGovernor::ThreadGovernor(int most) : most_(std::max(1, most)), choice_(most_) {}

std::int64_t ThreadGovernor::chunk_steps() const {
  const double rate = choice_ == most_ ? team_rate_ : single_rate_;
  if (!(rate > 0.0)) return kFewestSteps;
  return std::max<std::int64_t>(kFewestSteps, std::llround(rate * kChunkSeconds));
}

void ThreadGovernor::record(std::int64_t steps, double seconds) {
  if (most_ == 1 || steps <= 0 || !(seconds > 0.0)) return;
  const int ran_on = threads();
  rate_of(ran_on) = static_cast<double>(steps) / seconds;
  if (probing_) {
    probing_ = false;
    since_probe_ = 0;
    if (rate_of(ran_on) > kMargin * rate_of(choice_)) {
      choice_ = ran_on;
      wait_ = kShortestWait;
    } else {
      wait_ = std::min(2 * wait_, kLongestWait);
    }
    return;
  }
  if (++since_probe_ >= wait_) probing_ = true;
}

}  // namespace dmls::engine
