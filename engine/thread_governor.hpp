#pragma once
// How many threads the next steps run on, chosen from how fast the last ones ran.

#include <cstdint>
#include <functional>

namespace dmls::engine {

/// On a busy machine (other CPU-bound work on every core) a thread of a team is often
/// descheduled, and its partners wait for it at every barrier of a step — several per step — so
/// a team of two can run slower than one thread (docs/performance.md, "On a busy machine"). The
/// governor makes the slowdown no worse than the CPU share left: the steps run on the choice that
/// was faster, timed, and now and then on the other for kProbeSeconds (a probe), whose mean rate
/// is compared with the choice's mean rate since the last probe; the faster by a margin becomes the
/// choice: one thread when it is faster by kMarginToOne, the team when it is faster by
/// kMarginToTeam. The margins differ because the costs do: a team kept while it is a little
/// slower makes a two-thread run slower than a one-thread run, which a busy machine must never see,
/// while one thread kept while the team is a little faster loses only that little. Means over many
/// steps, because a busy team's rate is bimodal (fast while both threads hold a core, a tenth of
/// that while one waits for the other). A probe that loses doubles the time to the next, from
/// kShortestWait to kLongestWait seconds of steps, which bounds what probing costs a quiet machine
/// (where the team wins every probe) to 1-3 % in the first seconds and under 0.5 % after a minute;
/// a switch starts over. A process keeps one governor over its stages (DemSystem::set_governor), so
/// the waits carry over.
///
/// The engine's results do not depend on the thread count (each particle sums its contacts in a
/// fixed order), so the governor changes how long a run takes and nothing else.
class ThreadGovernor {
 public:
  /// `most`: the team size a run may use (omp_get_max_threads() when the run starts).
  explicit ThreadGovernor(int most);

  /// The threads the next chunk runs on, and how many steps it should take: about kChunkSeconds
  /// at the rate last measured on those threads (at least kFewestSteps).
  int threads() const { return probing_ ? other() : choice_; }
  std::int64_t chunk_steps() const;

  /// The last chunk ran `steps` steps in `seconds` on threads().
  void record(std::int64_t steps, double seconds);

  /// The choice most steps run on now, and the team size it was made for.
  int choice() const { return choice_; }
  int most() const { return most_; }

  static constexpr double kChunkSeconds = 0.05;
  static constexpr std::int64_t kFewestSteps = 20;
  static constexpr double kProbeSeconds = 0.15;
  static constexpr double kShortestWait = 1.0;  ///< s of steps between probes after a switch
  static constexpr double kLongestWait = 16.0;
  /// A probe must be this much faster than the choice to replace it (noise is not a reason): a
  /// probe's mean over kProbeSeconds scatters by 1-2 % on a quiet machine.
  static constexpr double kMarginToOne = 1.03;
  static constexpr double kMarginToTeam = 1.1;

 private:
  /// Steps and seconds accumulated over a phase (the choice's since the last probe, or a probe).
  struct Tally {
    double steps = 0.0;
    double seconds = 0.0;
    double rate() const { return seconds > 0.0 ? steps / seconds : 0.0; }
  };
  int other() const { return choice_ == most_ ? 1 : most_; }

  int most_;
  int choice_;
  bool probing_ = false;
  /// The first probe comes as soon as the team has a mean rate: a run that starts on a busy
  /// machine loses little before its first choice, and a quiet one pays one short probe.
  double wait_ = kProbeSeconds;
  Tally phase_;
  double choice_rate_ = 0.0;          ///< steps per second, the choice's over its last phase
  double last_rate_[2] = {0.0, 0.0};  ///< the latest chunk's on one thread [0] and on the team [1]
};

/// Runs `steps` steps through `run(chunk)`, which runs `chunk` of them, in timed chunks of about
/// kChunkSeconds on `governor`'s thread counts (omp_set_num_threads before each; the caller's
/// count comes back however the run ends). Untimed (`timed` false: a short run, a small system
/// whose loops run serially) the steps run as one chunk on the governor's choice. A governor
/// whose team is not omp_get_max_threads() starts over with that team; with one thread, `run`
/// runs the steps as they are.
void run_governed(ThreadGovernor& governor, std::int64_t steps, bool timed,
                  const std::function<void(std::int64_t)>& run);

}  // namespace dmls::engine
