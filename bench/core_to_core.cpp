// How long a cache line takes to travel from one core to the other and back.
//
// Two threads, each pinned to one core, pass a counter back and forth through one cache line:
// each waits until the other has written the value it expects, then writes the next. A round
// trip is two transfers of the line between the cores' caches. This is what a team's threads pay
// for every line one writes and the other reads, so the figure explains how much two threads of
// one run can gain over one (docs/performance.md, issue 27 item 1): a virtual machine's two vCPUs
// may sit on cores that share a last-level cache one minute and on cores that do not the next.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cores.hpp"

namespace {

struct alignas(64) Line {
  std::atomic<std::uint64_t> value{0};
};

/// Nanoseconds per round trip over `trips` round trips between cores `first` and `second`.
double round_trip_ns(int first, int second, std::uint64_t trips) {
  Line line;
  bool partner_pinned = false;  // written by the partner only, read after the join
  std::thread partner([&] {
    partner_pinned = dmls::bench::pin_to({second});
    for (std::uint64_t k = 1; k <= trips; ++k) {
      while (line.value.load(std::memory_order_acquire) != 2 * k - 1) {
      }
      line.value.store(2 * k, std::memory_order_release);
    }
  });
  const bool pinned = dmls::bench::pin_to({first});
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 1; k <= trips; ++k) {
    line.value.store(2 * k - 1, std::memory_order_release);
    while (line.value.load(std::memory_order_acquire) != 2 * k) {
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  partner.join();
  if (!pinned || !partner_pinned)
    throw std::runtime_error("could not pin the threads to the cores asked for");
  return std::chrono::duration<double, std::nano>(stop - start).count() /
         static_cast<double>(trips);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Round trip of a cache line between two cores"};
  int first = 0;
  int second = 1;
  std::uint64_t trips = 200000;
  int repeats = 5;
  app.add_option("--from", first, "the first core")->check(CLI::NonNegativeNumber);
  app.add_option("--to", second, "the second core")->check(CLI::NonNegativeNumber);
  app.add_option("--trips", trips, "round trips per measurement")->check(CLI::PositiveNumber);
  app.add_option("--repeats", repeats, "measurements; the median is printed")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const std::vector<int> cores = dmls::bench::allowed_cores();
  for (const int core : {first, second}) {
    if (std::find(cores.begin(), cores.end(), core) == cores.end()) {
      fmt::print(stderr, "error: core {} is not one this process may run on ({} of them)\n", core,
                 cores.size());
      return 2;
    }
  }
  if (first == second) {
    // Two threads spinning on one core would pass the line only when the scheduler swaps them.
    fmt::print(stderr, "error: --from and --to must be two different cores (both {})\n", first);
    return 2;
  }
  try {
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) times.push_back(round_trip_ns(first, second, trips));
    std::sort(times.begin(), times.end());
    fmt::print(
        "cores {} and {}: round trip of a cache line {:.1f} ns (median of {}, {:.1f} .. {:.1f})\n",
        first, second, times[times.size() / 2], repeats, times.front(), times.back());
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
