// ThreadGovernor: the team while it is faster, one thread while the team is slower (a busy
// machine), and back when the load goes; probes cost a quiet machine little.

#include <gtest/gtest.h>

#include <functional>

#include "engine/thread_governor.hpp"

namespace dmls::engine {
namespace {

/// Seconds spent on each thread count.
struct Spent {
  double single = 0.0;
  double team = 0.0;
};

/// Runs chunks for `seconds` of run time whose time per step is `seconds_per_step(threads,
/// chunk)`, with `others` tasks of other programs runnable; returns where the time went.
Spent run_for(ThreadGovernor& governor, double seconds,
              const std::function<double(int, int)>& seconds_per_step, double others = 0.0) {
  Spent spent;
  for (int chunk = 0; spent.single + spent.team < seconds; ++chunk) {
    const int threads = governor.threads();
    const std::int64_t steps = governor.chunk_steps();
    const double taken = static_cast<double>(steps) * seconds_per_step(threads, chunk);
    (threads == 1 ? spent.single : spent.team) += taken;
    governor.record(steps, taken, others);
  }
  return spent;
}

/// A quiet machine: two threads make 1.7 times one thread's speed.
double quiet(int threads, int) {
  return threads == 2 ? 1e-3 / 1.7 : 1e-3;
}
/// A busy one: one thread at half a core; the team fast while both threads hold a core, ten
/// times slower while one waits for its descheduled partner, in turns: on average slower than
/// one thread, though some of its chunks are faster.
double busy(int threads, int chunk) {
  if (threads == 1) return 2e-3;
  return chunk % 3 == 0 ? 1e-3 : 10e-3;
}

TEST(ThreadGovernor, KeepsTheTeamOnAQuietMachineAndProbesLittle) {
  ThreadGovernor governor(2);
  EXPECT_EQ(governor.threads(), 2);
  const Spent first = run_for(governor, 6.0, quiet);
  EXPECT_EQ(governor.choice(), 2);
  // Probes after 0.15, 1 and 2 s of steps, 0.15 s each: under 8 % of the first 6 s on one
  // thread (at 1/1.7 of the team's speed: 3 % of the time lost).
  EXPECT_LE(first.single, 0.08 * 6.0);
  EXPECT_GT(first.single, 0.0) << "it must look";
  const Spent later = run_for(governor, 120.0, quiet);
  EXPECT_LE(later.single, 0.015 * 120.0) << "then 0.15 s every 8, then 16 s: about 1 %";
  EXPECT_EQ(governor.choice(), 2);
}

TEST(ThreadGovernor, GoesToOneThreadWhenTheTeamIsSlowerAndBackWhenTheLoadGoes) {
  ThreadGovernor governor(2);
  run_for(governor, 3.0, quiet);
  ASSERT_EQ(governor.choice(), 2);
  // The load comes: the next probe, at most the longest wait away, finds one thread faster.
  run_for(governor, ThreadGovernor::kLongestWait + 1.0, busy);
  EXPECT_EQ(governor.choice(), 1);
  // Under the load, most of the time goes to one thread.
  const Spent loaded = run_for(governor, 60.0, busy);
  EXPECT_EQ(governor.choice(), 1);
  EXPECT_GE(loaded.single, 0.9 * 60.0);
  // The load goes: the team is back at the next probe.
  run_for(governor, ThreadGovernor::kLongestWait + 1.0, quiet);
  EXPECT_EQ(governor.choice(), 2);
}

TEST(ThreadGovernor, NoiseWithinTheMarginsChangesNothing) {
  ThreadGovernor team(2);
  // One thread 2 % faster than the team: within kMarginToOne (1.03), the team stays.
  run_for(team, 60.0, [](int threads, int) { return threads == 2 ? 1.02e-3 : 1e-3; });
  EXPECT_EQ(team.choice(), 2);
  // The team 5 % faster than one thread, on a governor that chose one: within kMarginToTeam
  // (1.1), one thread stays.
  ThreadGovernor one(2);
  run_for(one, 20.0, [](int threads, int) { return threads == 2 ? 2e-3 : 1.05e-3; });
  ASSERT_EQ(one.choice(), 1);
  run_for(one, 60.0, [](int threads, int) { return threads == 2 ? 1e-3 : 1.05e-3; });
  EXPECT_EQ(one.choice(), 1);
}

TEST(ThreadGovernor, ATeamAFewPerCentSlowerThanOneThreadIsLeft) {
  // A two-thread run must not be slower than a one-thread run: one thread 5 % faster is taken.
  ThreadGovernor governor(2);
  run_for(governor, 20.0, [](int threads, int) { return threads == 2 ? 1.05e-3 : 1e-3; });
  EXPECT_EQ(governor.choice(), 1);
}

// With the other programs' runnable tasks counted, a busy machine costs no team probe at all: a
// run that starts with two other tasks on two cores starts on one thread and stays there while
// they run, and the team is back at the first probe once they have gone.
TEST(ThreadGovernor, AMachineBusyByTheKernelsCountIsNotProbedWithTheTeam) {
  ThreadGovernor governor(2, 2.0);
  EXPECT_EQ(governor.threads(), 1) << "two other tasks on two cores: start on one thread";
  const Spent loaded = run_for(governor, 60.0, busy, 2.0);
  EXPECT_EQ(loaded.team, 0.0) << "no probe of the team while the cores are taken";
  EXPECT_EQ(governor.choice(), 1);
  run_for(governor, ThreadGovernor::kLongestWait + 1.0, quiet, 0.0);
  EXPECT_EQ(governor.choice(), 2) << "the load has gone: the team wins its probe";
  // Less than half a core taken on average: the team is probed, and its timing decides.
  ThreadGovernor light(2, 0.4);
  EXPECT_EQ(light.threads(), 2);
  run_for(light, 20.0, busy, 0.4);
  EXPECT_EQ(light.choice(), 1);
  const Spent probed = run_for(light, 40.0, busy, 0.4);
  EXPECT_GT(probed.team, 0.0);
}

TEST(ThreadGovernor, ChunksLastAboutTheirTimeAndOneThreadIsNeverGoverned) {
  ThreadGovernor governor(2);
  EXPECT_EQ(governor.chunk_steps(), ThreadGovernor::kFewestSteps) << "no rate measured yet";
  governor.record(100, 0.01);  // 10,000 steps per second
  EXPECT_EQ(governor.chunk_steps(), 500) << "0.05 s at 10,000 steps/s";
  ThreadGovernor alone(1);
  run_for(alone, 30.0, busy);
  EXPECT_EQ(alone.threads(), 1);
  EXPECT_EQ(alone.choice(), 1);
}

}  // namespace
}  // namespace dmls::engine
