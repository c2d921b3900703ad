#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "engine/block_queue.hpp"

using dmls::engine::BlockQueue;

namespace {

/// How often each block of `count` particles in blocks of 64 was taken by a team of `team`
/// threads from a queue reset for `threads`; block b's work grows with b, so the shares are
/// uneven and the threads take blocks from each other.
std::vector<int> times_taken(std::size_t count, int threads, int team) {
  BlockQueue queue;
  queue.reset(count, 64, threads);
  std::vector<int> taken((count + 63) / 64, 0);
#pragma omp parallel num_threads(team)
  queue.run([&](std::size_t block) {
    volatile double work = 0.0;
    for (std::size_t k = 0; k < 2000 * block; ++k) work = work + 1.0;
#pragma omp atomic
    ++taken[block];
  });
  return taken;
}

}  // namespace

TEST(BlockQueue, EveryBlockIsTakenExactlyOnceForAnyTeam) {
  for (const std::size_t count : {1u, 64u, 65u, 1000u, 14580u}) {
    for (const int threads : {1, 2, 3, 4}) {
      for (const int team : {1, 2, 4}) {
        const std::vector<int> taken = times_taken(count, threads, team);
        for (std::size_t b = 0; b < taken.size(); ++b) {
          ASSERT_EQ(taken[b], 1) << "block " << b << " of " << count << " particles, queue for "
                                 << threads << " threads, team of " << team;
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
  queue.run([&](std::size_t block) { order.push_back(block); });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 7, 6, 5, 4}));
}
