#pragma once
// How concurrent jobs share a process's threads: as many jobs at a time as there are threads and
// jobs, the threads split evenly between them, so the cores are never oversubscribed. The
// threaded executor runs beds and points so, and the cost estimates count on it.

#include <algorithm>
#include <cstddef>

namespace dmls::campaign {

struct Sharing {
  int workers = 1;       ///< jobs at a time
  int threads_each = 1;  ///< OpenMP threads of each
};

inline Sharing share(int threads, std::size_t jobs) {
  const int workers = std::max(1, std::min(threads, static_cast<int>(jobs)));
  return {workers, std::max(1, threads / workers)};
}

}  // namespace dmls::campaign
