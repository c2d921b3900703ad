// ThreadGovernor: the team while it is faster, one thread while the team is slower (a busy
// machine), and back when the load goes; probes rare on a quiet machine.

#include <gtest/gtest.h>

#include <functional>

#include "engine/thread_governor.hpp"

namespace dmls::engine {
namespace {

/// Runs `chunks` chunks whose time per step is `seconds_per_step(threads)`; returns how many ran
/// on one thread.
int run_chunks(ThreadGovernor& governor, int chunks,
               const std::function<double(int)>& seconds_per_step) {
  int single = 0;
  for (int c = 0; c < chunks; ++c) {
    const int threads = governor.threads();
    const std::int64_t steps = governor.chunk_steps();
    single += threads == 1 ? 1 : 0;
    governor.record(steps, static_cast<double>(steps) * seconds_per_step(threads));
  }
  return single;
}

/// A quiet machine: two threads make 1.7 times one thread's speed.
double quiet(int threads) {
  return threads == 2 ? 1e-3 / 1.7 : 1e-3;
}
/// A busy one: the team waits at its barriers for a descheduled thread, three times slower.
double busy(int threads) {
  return threads == 2 ? 3e-3 : 2e-3;
}

TEST(ThreadGovernor, KeepsTheTeamOnAQuietMachineAndProbesRarely) {
  ThreadGovernor governor(2);
  EXPECT_EQ(governor.threads(), 2);
  const int single = run_chunks(governor, 1000, quiet);
  EXPECT_EQ(governor.choice(), 2);
  // Probes after 4, 8, 16, 32 and then every 64 chunks: 4 + 15 = 19 of 1000 chunks, each at
  // 1/1.7 of the team's speed: about 1 % of the time lost.
  EXPECT_LE(single, 20);
  EXPECT_GE(single, 5) << "it must keep looking";
}

TEST(ThreadGovernor, GoesToOneThreadWhenTheTeamIsSlowerAndBackWhenTheLoadGoes) {
  ThreadGovernor governor(2);
  run_chunks(governor, 10, quiet);
  ASSERT_EQ(governor.choice(), 2);
  // The load comes: the next probe, at most the longest wait away, finds one thread faster.
  int chunks = 0;
  for (; governor.choice() == 2 && chunks < 70; ++chunks) run_chunks(governor, 1, busy);
  EXPECT_EQ(governor.choice(), 1) << "after " << chunks << " chunks";
  EXPECT_LE(chunks, ThreadGovernor::kLongestWait + 1);
  // Under the load, most chunks then run on one thread.
  EXPECT_GE(run_chunks(governor, 500, busy), 480);
  // The load goes: the team is back at the next probe, at most the longest wait away (3 s of
  // 50 ms chunks).
  chunks = 0;
  for (; governor.choice() == 1 && chunks < 70; ++chunks) run_chunks(governor, 1, quiet);
  EXPECT_EQ(governor.choice(), 2);
  EXPECT_LE(chunks, ThreadGovernor::kLongestWait + 1);
}

TEST(ThreadGovernor, NoiseWithinTheMarginChangesNothing) {
  ThreadGovernor governor(2);
  // One thread 5 % faster than the team: not worth a switch (kMargin 1.1).
  run_chunks(governor, 500, [](int threads) { return threads == 2 ? 1.05e-3 : 1e-3; });
  EXPECT_EQ(governor.choice(), 2);
}

TEST(ThreadGovernor, ChunksLastAboutTheirTimeAndOneThreadIsNeverGoverned) {
  ThreadGovernor governor(2);
  EXPECT_EQ(governor.chunk_steps(), ThreadGovernor::kFewestSteps) << "no rate measured yet";
  governor.record(100, 0.01);  // 10,000 steps per second
  EXPECT_EQ(governor.chunk_steps(), 500) << "0.05 s at 10,000 steps/s";
  ThreadGovernor alone(1);
  run_chunks(alone, 100, busy);
  EXPECT_EQ(alone.threads(), 1);
  EXPECT_EQ(alone.choice(), 1);
}

}  // namespace
}  // namespace dmls::engine
