#pragma once
// What a campaign costs on this machine, measured before it runs.
//
// A bed's minutes are the mechanics of its pour and recoat, and their speed depends on the
// machine and on what else it runs (a busy workstation made a 5 s bed take 3 minutes). A fixed
// rate cannot know that, so the estimate comes from a probe: the bed's poured particles on a
// touching lattice, run for a few hundred steps now on the threads the bed will get, give this
// machine's particle-steps per second (a real pour's, within the spread docs/performance.md
// records); the bed's steps (the fall, the settling, the blade's sweep) at that rate are the
// estimate. `--dry-run` prints it, and a run logs it beside the time each bed took.
// A point (thermal stages on a copy of its bed, seconds) is estimated from the points the store
// already holds, when it holds any.

#include <filesystem>
#include <optional>

#include "config/config.hpp"

namespace dmls::campaign {

struct BedCost {
  double seconds = 0.0;                    ///< the estimated wall time of one bed
  double particle_steps_per_second = 0.0;  ///< measured by the probe
  double probe_seconds = 0.0;              ///< what the probe took
  double particles = 0.0;                  ///< poured
  double steps = 0.0;                      ///< of the bed's mechanics, estimated
};

/// Probes the bed of `config` on `threads` threads (writes nothing; about a second on the
/// reference bed) and estimates the whole bed's cost. A campaign with a powder.file makes no
/// bed: zero.
BedCost probe_bed_cost(const config::Config& config, int threads);

/// What the store in `directory` holds from earlier runs (on this machine or another): how many
/// simulations are done (a failed one runs again), and their median wall time (nothing when
/// none). Reads, never writes.
struct StoredPoints {
  std::size_t done = 0;
  std::optional<double> median_seconds;
};
StoredPoints stored_points(const std::filesystem::path& directory);

}  // namespace dmls::campaign
