#pragma once
// How many threads the next steps run on, chosen from how fast the last ones ran.

#include <cstdint>

namespace dmls::engine {

/// On a busy machine (other CPU-bound work on every core) a thread of a team is often
/// descheduled, and its partners wait for it at every barrier of a step — several per step — so
/// a team of two can run slower than one thread (docs/performance.md, "On a busy machine"). The
/// governor makes the slowdown no worse than the CPU share left: the run advances in chunks, each
/// timed; most chunks run on the choice that was faster, and now and then one runs on the other
/// (a probe), so the choice follows the machine's load. A probe that loses waits twice as long
/// for the next, up to kLongestWait chunks (about 1 % of the time lost on a quiet machine, where
/// the team wins every probe); a switch starts over.
///
/// The engine's results do not depend on the thread count (each particle sums its contacts in a
/// fixed order), so the governor changes how long a run takes and nothing else.
class ThreadGovernor {
 public:
  /// `most`: the team size a run may use (omp_get_max_threads() when the run starts).
  explicit ThreadGovernor(int most);

  /// The threads the next chunk runs on, and how many steps it should take: enough for about
  /// kChunkSeconds at the last measured rate (at least kFewestSteps).
  int threads() const { return probing_ ? other() : choice_; }
  std::int64_t chunk_steps() const;

  /// The last chunk ran `steps` steps in `seconds` on threads().
  void record(std::int64_t steps, double seconds);

  /// The choice most chunks run on now, and the team size it was made for.
  int choice() const { return choice_; }
  int most() const { return most_; }

  static constexpr double kChunkSeconds = 0.05;
  static constexpr std::int64_t kFewestSteps = 20;
  static constexpr int kShortestWait = 4;  ///< chunks between probes after a switch
  static constexpr int kLongestWait = 64;
  /// A probe must be this much faster than the choice to replace it (noise is not a reason).
  static constexpr double kMargin = 1.1;

 private:
  int other() const { return choice_ == most_ ? 1 : most_; }
  double& rate_of(int threads) { return threads == most_ ? team_rate_ : single_rate_; }

  int most_;
  int choice_;
  bool probing_ = false;
  int wait_ = kShortestWait;  ///< chunks between probes
  int since_probe_ = 0;
  double team_rate_ = 0.0;  ///< steps per second, the latest chunk's on each choice
  double single_rate_ = 0.0;
};

}  // namespace dmls::engine
