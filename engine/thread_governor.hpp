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
/// What the timings cannot see before a probe has run is measured too: while the steps run on one
/// thread, the other programs' runnable tasks (runnable_others, from the kernel's count) are
/// averaged over the last kLoadMemory seconds, and a probe of the team is skipped, as if lost, when
/// they hold on average at least kBusyShare of every core the team would add — a team probe there
/// is lost before it starts, at 0.5-0.8 of one thread's rate (docs/performance.md). A run that
/// starts on such a machine starts on one thread. Where the count is not available it reads 0, and
/// the timings alone decide, as before.
///
/// The engine's results do not depend on the thread count (each particle sums its contacts in a
/// fixed order), so the governor changes how long a run takes and nothing else.
class ThreadGovernor {
 public:
  /// `most`: the team size a run may use (omp_get_max_threads() when the run starts);
  /// `others`: the other programs' runnable tasks then (runnable_others), which start it on one
  /// thread when they hold the cores the team would add.
  explicit ThreadGovernor(int most, double others = 0.0);

  /// The threads the next chunk runs on, and how many steps it should take: about kChunkSeconds
  /// at the rate last measured on those threads (at least kFewestSteps).
  int threads() const { return probing_ ? other() : choice_; }
  std::int64_t chunk_steps() const;

  /// The last chunk ran `steps` steps in `seconds` on threads(), while `others` tasks of other
  /// programs were runnable (runnable_others; only read while on one thread).
  void record(std::int64_t steps, double seconds, double others = 0.0);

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
  /// Other programs' runnable tasks per core the team would add, on average, above which the
  /// team is not probed: half a core each leaves the team's threads waiting for descheduled
  /// partners at every barrier.
  static constexpr double kBusyShare = 0.5;
  /// The time constant of the load's running mean, s of steps.
  static constexpr double kLoadMemory = 1.0;

 private:
  /// Steps and seconds accumulated over a phase (the choice's since the last probe, or a probe).
  struct Tally {
    double steps = 0.0;
    double seconds = 0.0;
    double rate() const { return seconds > 0.0 ? steps / seconds : 0.0; }
  };
  int other() const { return choice_ == most_ ? 1 : most_; }
  bool busy(double others) const { return others >= kBusyShare * (most_ - 1); }

  int most_;
  int choice_;
  bool probing_ = false;
  /// The first probe comes as soon as the team has a mean rate: a run that starts on a busy
  /// machine loses little before its first choice, and a quiet one pays one short probe.
  double wait_ = kProbeSeconds;
  Tally phase_;
  double choice_rate_ = 0.0;  ///< steps per second, the choice's over its last phase
  double others_ = 0.0;       ///< running mean of the other programs' runnable tasks, on one thread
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

/// Runs what lies outside a governed loop — a stage's setup: its contacts, its stable step — on
/// the threads the governor would choose: its choice once it has one, else one thread when the
/// machine is busy now (runnable_others), so that a busy machine's team does not collapse there
/// either. end() (or the destructor) gives the caller's thread count back, before run_governed,
/// which governs the whole team.
class SetupThreads {
 public:
  explicit SetupThreads(const ThreadGovernor& governor);
  SetupThreads(const SetupThreads&) = delete;
  SetupThreads& operator=(const SetupThreads&) = delete;
  ~SetupThreads() { end(); }
  void end();

 private:
  int restore_ = 0;  ///< the caller's count, while another is set
};

/// The tasks of other programs runnable on the machine now: the kernel's count of running tasks
/// (procs_running in /proc/stat) less the calling thread; 0 where there is no such count.
double runnable_others();

}  // namespace dmls::engine
