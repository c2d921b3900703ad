// The powder-bed benchmark: 14,580 spheres of 30 um in a 1.8 x 0.9 mm box with five walls
// (bench/data/, described in docs/performance.md), settled from a jittered lattice or timed on
// the dense settled bed. Prints particle-steps per second and contacts per second.
// --conduction conducts heat every step as well, as the benchmark problem states it: the bed
// starts at 300 K, the plate is held at 400 K and the side walls are adiabatic.
//
//   dmls-bench-powder-bed --start settled --steps 10000 --threads 1
//   dmls-bench-powder-bed --start settled --steps 10000 --threads 1 --conduction
//   dmls-bench-powder-bed --start lattice --steps 60000 --write-settled out.csv
//   dmls-bench-powder-bed --start settled --tiles 10x10 --steps 200     (scaling)
//   dmls-bench-powder-bed --start settled --steps 10000 --segments 10   (spread of the rate)
//   dmls-bench-powder-bed --start settled --steps 10000 --segments 20 --threads 2 --paired
//       (each segment on 1 thread pinned to each of 2 cores, then on 2 threads, back to back:
//       the speed-up, paired, against the mean and the faster of the cores)

#include <fmt/format.h>
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "benchmark_powder.hpp"
#include "cores.hpp"
#include "engine/dem_system.hpp"
#include "engine/io/particle_csv.hpp"
#include "engine/openmp_wait.hpp"

namespace {

using namespace dmls::engine;

constexpr double kLength = 1.8e-3;
constexpr double kWidth = 0.9e-3;
constexpr double kHeight = 0.6e-3;
constexpr double kBedTemperature = 300.0;    ///< K, every particle at the start
constexpr double kPlateTemperature = 400.0;  ///< K, with --conduction

/// The bed repeated tiles_x by tiles_y times in x and y.
Particles tiled(const Particles& bed, int tiles_x, int tiles_y) {
  Particles out;
  out.reserve(bed.size() * static_cast<std::size_t>(tiles_x * tiles_y));
  for (int ty = 0; ty < tiles_y; ++ty) {
    for (int tx = 0; tx < tiles_x; ++tx) {
      const Vec3 shift{tx * kLength, ty * kWidth, 0.0};
      for (std::size_t i = 0; i < bed.size(); ++i) {
        out.add({bed.position[i] + shift,
                 bed.velocity[i],
                 {},
                 bed.radius[i],
                 bed.mass[i] / (4.0 / 3.0 * 3.14159265358979323846 * std::pow(bed.radius[i], 3)),
                 0,
                 kBedTemperature});
      }
    }
  }
  return out;
}

/// The plate and four side walls; the plate is held at `plate_temperature` when given.
std::vector<Wall> five_walls(double length, double width, std::optional<double> plate_temperature) {
  const double forever = std::numeric_limits<double>::infinity();
  return {{PlaneWall({0, 0, 0}, {0, 0, 1}), {}, forever, 0, plate_temperature},
          {PlaneWall({0, 0, 0}, {1, 0, 0}), {}, forever, 0},
          {PlaneWall({length, 0, 0}, {-1, 0, 0}), {}, forever, 0},
          {PlaneWall({0, 0, 0}, {0, 1, 0}), {}, forever, 0},
          {PlaneWall({0, width, 0}, {0, -1, 0}), {}, forever, 0}};
}

void print_heat(const DemSystem& system) {
  const auto& t = system.particles().temperature;
  const HeatLedger books = system.heat_ledger();
  fmt::print(
      "temperatures {:.1f} .. {:.1f} K, heat from the plate {:.4e} J, stored {:.4e} J, "
      "imbalance {:.2e} J\n",
      *std::min_element(t.begin(), t.end()), *std::max_element(t.begin(), t.end()),
      -books.lost_to_walls, books.stored, books.imbalance());
}

/// Each segment's rate, then the best and the median: on a machine whose cores change speed from
/// minute to minute (docs/performance.md) the spread says how much a single figure can be trusted.
void print_segments(std::vector<double> rates) {
  fmt::print("segments (M particle-steps/s):");
  for (const double rate : rates) fmt::print(" {:.3f}", rate);
  std::sort(rates.begin(), rates.end());
  const std::size_t n = rates.size();
  const double median = n % 2 ? rates[n / 2] : 0.5 * (rates[n / 2 - 1] + rates[n / 2]);
  fmt::print("\nsegments best {:.3f} M, median {:.3f} M\n", rates.back(), median);
}

/// The median and the quartiles of `values`.
std::string quartiles(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const auto quantile = [&](double q) {
    return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5)];
  };
  return fmt::format("median {:.2f}, quartiles {:.2f} .. {:.2f}", quantile(0.5), quantile(0.25),
                     quantile(0.75));
}

/// Each segment's speed-up: its rate on `threads` threads over its rates on one thread pinned to
/// each core (`one[k][c]`), timed back to back, against the mean and against the faster core;
/// then their medians and quartiles. Pairs made within a second of each other compare the thread
/// counts in the same state of the machine, and the cores' own rates show when they do not run at
/// one speed (a virtual machine's need not), when a speed-up against one of them is not the
/// parallel efficiency.
void print_speedups(const std::vector<std::vector<double>>& one, const std::vector<double>& many,
                    int threads) {
  std::vector<double> of_mean, of_fastest;
  fmt::print("paired segments (M particle-steps/s, 1 thread on each core / {} threads):", threads);
  for (std::size_t k = 0; k < one.size(); ++k) {
    double sum = 0.0, fastest = 0.0;
    for (const double rate : one[k]) {
      fmt::print(" {:.2f}", rate);
      sum += rate;
      fastest = std::max(fastest, rate);
    }
    fmt::print(" / {:.2f};", many[k]);
    of_mean.push_back(many[k] / (sum / static_cast<double>(one[k].size())));
    of_fastest.push_back(many[k] / fastest);
  }
  fmt::print("\nspeed-up from 1 to {} threads, against the cores' mean: {}\n", threads,
             quartiles(of_mean));
  fmt::print("speed-up from 1 to {} threads, against the faster core: {}\n", threads,
             quartiles(of_fastest));
}

}  // namespace

int main(int argc, char** argv) {
  dmls::engine::start_again_with_short_openmp_spin(argv);
  std::string start = "settled";
  std::string tiles = "1x1";
  std::string data_dir = DMLS_BENCH_DATA;
  std::string write_settled;
  long long steps = 10000;
  long long segments = 1;
  double near_skin_fraction = DemSettings{}.near_skin_fraction;
  bool fixed_threads = false;
  int threads = 1;
  bool conduction = false;
  bool paired = false;
  CLI::App app{"DEM powder-bed benchmark (docs/performance.md)"};
  app.add_option("--start", start, "lattice or settled")
      ->check(CLI::IsMember({"lattice", "settled"}));
  app.add_option("--steps", steps, "time steps to time")->check(CLI::PositiveNumber);
  app.add_option("--segments", segments, "time the steps in this many equal segments")
      ->check(CLI::PositiveNumber);
  app.add_flag("--fixed-threads", fixed_threads,
               "every step on --threads threads (no ThreadGovernor), to measure its cost");
  app.add_option("--near-skin-fraction", near_skin_fraction,
                 "skin of the near list the kernels scan, as a fraction of the skin")
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--threads", threads, "OpenMP threads")->check(CLI::PositiveNumber);
  app.add_option("--tiles", tiles, "replicate the bed NxM times in x and y");
  app.add_option("--data", data_dir, "folder of lattice_14580.csv and settled_14580.csv");
  app.add_option("--write-settled", write_settled, "write the final state to this CSV");
  app.add_flag("--conduction", conduction,
               "conduct heat every step (bed at 300 K, plate at 400 K)");
  app.add_flag("--paired", paired,
               "run each segment on one thread pinned to each of --threads cores too, just "
               "before its run on --threads threads");
  CLI11_PARSE(app, argc, argv);
  int tiles_x = 1;
  int tiles_y = 1;
  if (std::sscanf(tiles.c_str(), "%dx%d", &tiles_x, &tiles_y) != 2 || tiles_x < 1 || tiles_y < 1) {
    std::fprintf(stderr, "--tiles: expected NxM, got '%s'\n", tiles.c_str());
    return 2;
  }
  if (segments > steps) {
    std::fprintf(stderr, "--segments %lld is more than --steps %lld\n", segments, steps);
    return 2;
  }
  omp_set_num_threads(threads);
  const std::vector<int> cores = dmls::bench::allowed_cores();
  if (paired && cores.size() < static_cast<std::size_t>(threads)) {
    std::fprintf(stderr, "--paired: %d threads but %zu cores to pin one-thread runs to\n", threads,
                 cores.size());
    return 2;
  }

  const Particles bed = read_particle_csv(fmt::format("{}/{}_14580.csv", data_dir, start),
                                          {7800.0, kBedTemperature, 0});
  Particles particles = tiled(bed, tiles_x, tiles_y);
  const Material powder = dmls::bench::benchmark_powder();
  DemSettings settings;
  settings.time_step = 5e-7;
  settings.skin = 15e-6;
  settings.near_skin_fraction = near_skin_fraction;
  settings.domain = {{-1e-3, -1e-3, -1e-3},
                     {tiles_x * kLength + 1e-3, tiles_y * kWidth + 1e-3, kHeight + 1e-3}};
  settings.conduction = conduction;
  settings.adapt_threads = !fixed_threads;
  const std::optional<double> plate = conduction ? std::optional(kPlateTemperature) : std::nullopt;
  DemSystem system(std::move(particles), {powder},
                   five_walls(tiles_x * kLength, tiles_y * kWidth, plate), settings);

  const auto timed_seconds = [&](long long count) {
    const auto segment_begin = std::chrono::steady_clock::now();
    system.run(count);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - segment_begin).count();
  };
  const auto rate = [&](long long count, double time) {
    return static_cast<double>(system.particles().size()) * static_cast<double>(count) / time / 1e6;
  };
  std::vector<double> segment_rates;
  std::vector<std::vector<double>> one_thread_rates;  // per segment, per core
  double seconds = 0.0;                               // on --threads threads
  for (long long segment = 0; segment < segments; ++segment) {
    const long long segment_steps = steps * (segment + 1) / segments - steps * segment / segments;
    if (paired) {
      // Only the calling thread is pinned: the team's other threads were started (unpinned) when
      // the system was built, and the pinning is undone before the run on --threads threads.
      omp_set_num_threads(1);
      one_thread_rates.emplace_back();
      for (int c = 0; c < threads; ++c) {
        if (!dmls::bench::pin_to({cores[static_cast<std::size_t>(c)]})) {
          std::fprintf(stderr, "--paired: cannot pin to core %d\n", cores[c]);
          return 2;
        }
        one_thread_rates.back().push_back(rate(segment_steps, timed_seconds(segment_steps)));
      }
      dmls::bench::pin_to(cores);
      omp_set_num_threads(threads);
    }
    const double segment_seconds = timed_seconds(segment_steps);
    seconds += segment_seconds;
    segment_rates.push_back(rate(segment_steps, segment_seconds));
  }
  const double particle_steps =
      static_cast<double>(system.particles().size()) * static_cast<double>(steps);
  const double contacts = static_cast<double>(system.contacts() + system.wall_contacts());
  fmt::print("start {}, tiles {}x{}, {} particles, {} steps, {} threads, conduction {}\n", start,
             tiles_x, tiles_y, system.particles().size(), steps, threads,
             conduction ? "on" : "off");
  fmt::print("wall time {:.3f} s\n", seconds);
  fmt::print("particle-steps/s {:.3f} M\n", particle_steps / seconds / 1e6);
  fmt::print("contacts at end {:.0f} ({:.2f} per particle), contact-steps/s {:.3f} M\n", contacts,
             contacts / static_cast<double>(system.particles().size()),
             contacts * static_cast<double>(steps) / seconds / 1e6);
  const NeighborList& list = system.neighbors();
  const auto per_particle = [&](std::size_t pairs) {
    return static_cast<double>(pairs) / static_cast<double>(system.particles().size());
  };
  fmt::print("neighbour pairs {} ({:.2f} per particle), list builds {}\n", list.candidate_pairs(),
             per_particle(list.candidate_pairs()), list.builds());
  fmt::print("near pairs {} ({:.2f} per particle, near skin {:.3g} um), selections {}\n",
             list.pairs(), per_particle(list.pairs()), list.near_skin() * 1e6, list.selections());
  fmt::print("ns per particle-step {:.1f}\n", seconds / particle_steps * 1e9);
  if (segments > 1) print_segments(segment_rates);
  if (paired) print_speedups(one_thread_rates, segment_rates, threads);
  if (conduction) print_heat(system);
  if (!write_settled.empty()) write_particle_csv(write_settled, system.particles());
  return 0;
}
