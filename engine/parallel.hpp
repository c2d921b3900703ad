#pragma once
// When a loop is worth running on several threads: below a few thousand iterations the cost of
// waking the team exceeds the work (a two-sphere impact would otherwise run slower on two cores
// than on one). Results do not depend on it: every loop writes each output from one iteration.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dmls::engine {

constexpr std::int64_t kMinParallelLoop = 2048;

/// A share [begin, end) of `count` particles for `thread` of `threads`: contiguous, in thread
/// order, the sizes equal up to one (the first count % threads threads take one more). Every
/// kernel of a step hands each thread the particles of its share first (through a BlockQueue,
/// which then lets a thread help with another share), so that a thread works on the same
/// particles throughout a step and from step to step: their data then stays in its core's caches
/// instead of moving between cores (docs/performance.md, session 8).
struct Share {
  std::size_t begin = 0;
  std::size_t end = 0;
};

inline Share share_of(std::size_t count, std::size_t thread, std::size_t threads) {
  const std::size_t size = count / threads;
  const std::size_t larger = count % threads;
  const std::size_t begin = thread * size + std::min(thread, larger);
  return {begin, begin + size + (thread < larger ? 1 : 0)};
}

/// The sum of `values` in an order fixed by the data alone: fixed-size blocks summed in
/// parallel, then the block sums in order. An OpenMP reduction would add in an order that depends
/// on the thread count, and energy ledgers must not.
inline double deterministic_sum(const std::vector<double>& values) {
  constexpr std::int64_t kBlock = 4096;
  const auto count = static_cast<std::int64_t>(values.size());
  const std::int64_t blocks = (count + kBlock - 1) / kBlock;
  std::vector<double> partial(static_cast<std::size_t>(blocks), 0.0);
#pragma omp parallel for schedule(static) if (blocks > 1)
  for (std::int64_t b = 0; b < blocks; ++b) {
    double sum = 0.0;
    const std::int64_t end = b * kBlock + kBlock < count ? b * kBlock + kBlock : count;
    for (std::int64_t i = b * kBlock; i < end; ++i) sum += values[static_cast<std::size_t>(i)];
    partial[static_cast<std::size_t>(b)] = sum;
  }
  double total = 0.0;
  for (const double p : partial) total += p;
  return total;
}

}  // namespace dmls::engine
