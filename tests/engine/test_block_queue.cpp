#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "engine/block_queue.hpp"

using dmls::engine::BlockQueue;

namespace {

/// How often each of `count` particles in blocks of 64 was handed out to a team of `team`
/// threads from a queue reset for `threads`; a block's work grows with its position, so the
/// shares are uneven and the threads take blocks from each other.
std::vector<int> times_taken(std::size_t count, int threads, int team) {
  BlockQueue queue;
  queue.reset(count, 64, threads);
  std::vector<int> taken(count, 0);
#pragma omp parallel num_threads(team)
  queue.run([&](std::size_t begin, std::size_t end) {
    volatile double work = 0.0;
    for (std::size_t k = 0; k < 30 * begin; ++k) work = work + 1.0;
    for (std::size_t i = begin; i < end; ++i) {
#pragma omp atomic
      ++taken[i];
    }
  });
  return taken;
}

}  // namespace

TEST(BlockQueue, EveryParticleIsHandedOutExactlyOnceForAnyTeam) {
  for (const std::size_t count : {1u, 64u, 65u, 1000u, 14580u}) {
    for (const int threads : {1, 2, 3, 4}) {
      for (const int team : {1, 2, 4}) {
        const std::vector<int> taken = times_taken(count, threads, team);
        for (std::size_t i = 0; i < taken.size(); ++i) {
          ASSERT_EQ(taken[i], 1) << "particle " << i << " of " << count << ", queue for " << threads
                                 << " threads, team of " << team;
        }
      }
    }
  }
}

TEST(BlockQueue, AThreadStartsOnTheBlocksOfItsOwnShare) {
  // One thread alone takes the blocks in order: its own share from the front, then the others'
  // from the back.
  BlockQueue queue;
  queue.reset(64 * 8, 64, 2);
  std::vector<std::size_t> order;
  queue.run([&](std::size_t begin, std::size_t end) {
    EXPECT_EQ(end, begin + 64);
    order.push_back(begin / 64);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 7, 6, 5, 4}));
}

TEST(BlockQueue, AParticleKnowsWhereItsShareEnds) {
  BlockQueue queue;
  queue.reset(1001, 64, 3);  // shares [0, 334), [334, 668), [668, 1001)
  EXPECT_EQ(queue.share_end(0), 334u);
  EXPECT_EQ(queue.share_end(333), 334u);
  EXPECT_EQ(queue.share_end(334), 668u);
  EXPECT_EQ(queue.share_end(667), 668u);
  EXPECT_EQ(queue.share_end(668), 1001u);
  EXPECT_EQ(queue.share_end(1000), 1001u);
  queue.reset(1001, 64, 1);
  EXPECT_EQ(queue.share_end(500), 1001u);
}
