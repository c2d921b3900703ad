#pragma once
// Blocks of a loop shared by the threads of a team: fixed shares first, the rest taken from the
// back of the busiest share.

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "engine/parallel.hpp"

namespace dmls::engine {

/// Hands out the blocks of a loop (blocks of `block_size` particles) to the threads of a team.
/// Thread t first takes, from the front, the blocks that start in its share (share_of) of the
/// particles, so that it works on the particles whose data its core's caches hold from the other
/// kernels; a thread whose blocks are done takes blocks from the back of the share with the most
/// left. A core that runs slower (a virtual machine's cores need not run at one speed) or a share
/// that carries more contacts then costs only the blocks that move, not a wait at the barrier.
/// Every block is taken exactly once, whoever takes it, so results do not depend on the thread
/// count. Shares of threads the team did not get are taken by the others.
class BlockQueue {
 public:
  /// Before the team starts: `count` particles in blocks of `block_size`, for a team of up to
  /// `threads` threads.
  void reset(std::size_t count, std::size_t block_size, int threads) {
    count_ = count;
    block_size_ = block_size;
    threads_ = static_cast<std::size_t>(threads < 1 ? 1 : threads);
    if (capacity_ < threads_) {
      ranges_ = std::make_unique<Range[]>(threads_);
      capacity_ = threads_;
    }
    for (std::size_t t = 0; t < threads_; ++t) {
      const Share share = share_of(count, t, threads_);
      const std::uint64_t front = (share.begin + block_size - 1) / block_size;
      const std::uint64_t back = (share.end + block_size - 1) / block_size;
      ranges_[t].front_back.store(front | back << 32, std::memory_order_relaxed);
    }
  }

  /// The end of the share that holds particle `particle` (the next share's particles are, at
  /// first, another thread's).
  std::size_t share_end(std::size_t particle) const {
    for (std::size_t t = 0; t < threads_; ++t) {
      const Share share = share_of(count_, t, threads_);
      if (particle < share.end) return share.end;
    }
    return count_;
  }

  /// Called by every thread of the team (or by one thread alone, which then takes every block):
  /// calls body(begin, end) with the particles [begin, end) of each block the calling thread
  /// takes.
  template <class Body>
  void run(Body&& body) {
    const auto own = static_cast<std::size_t>(omp_get_thread_num());
    std::uint64_t block = 0;
    const auto visit = [&] {
      const std::size_t begin = static_cast<std::size_t>(block) * block_size_;
      body(begin, std::min(begin + block_size_, count_));
    };
    while (own < threads_ && take(ranges_[own], true, block)) visit();
    for (;;) {
      Range* busiest = nullptr;
      std::uint64_t most = 0;
      for (std::size_t t = 0; t < threads_; ++t) {
        const std::uint64_t left = remaining(ranges_[t].front_back.load(std::memory_order_relaxed));
        if (left > most) {
          most = left;
          busiest = &ranges_[t];
        }
      }
      if (busiest == nullptr) return;
      if (take(*busiest, false, block)) visit();
    }
  }

 private:
  /// Blocks [front, back) of one share, packed in one word so that both ends change atomically.
  struct alignas(64) Range {
    std::atomic<std::uint64_t> front_back{0};
  };

  static std::uint64_t remaining(std::uint64_t packed) {
    const std::uint64_t front = packed & 0xffffffffu;
    const std::uint64_t back = packed >> 32;
    return back > front ? back - front : 0;
  }

  /// Takes the block at the front (the share's owner) or at the back (another thread).
  static bool take(Range& range, bool from_front, std::uint64_t& block) {
    std::uint64_t packed = range.front_back.load(std::memory_order_relaxed);
    for (;;) {
      if (remaining(packed) == 0) return false;
      const std::uint64_t front = packed & 0xffffffffu;
      const std::uint64_t back = packed >> 32;
      const std::uint64_t next = from_front ? packed + 1 : (front | (back - 1) << 32);
      if (range.front_back.compare_exchange_weak(packed, next, std::memory_order_relaxed)) {
        block = from_front ? front : back - 1;
        return true;
      }
    }
  }

  std::unique_ptr<Range[]> ranges_;
  std::size_t capacity_ = 0;
  std::size_t threads_ = 1;
  std::size_t count_ = 0;
  std::size_t block_size_ = 1;
};

}  // namespace dmls::engine
