#pragma once
// Replicates: the same point run on several powder beds, so that a campaign sees its noise.
//
// One bed is one realisation of a random packing: its particles' sizes and places, and where the
// scan lines fall on them. A response measured on one bed mixes the factors' effect with that
// realisation's. `campaign.replicates = N` pours every bed configuration N times, with seeds
// derived from `campaign.seed`, and runs every point on each of them: replicate r of every point
// uses bed r (common random numbers, so that differences between points are not blurred by
// differences between their beds). With random scan placement (`campaign.scan_placement`, on by
// default when N > 1) replicate r also shifts the scan rectangle by its own fraction of a hatch.

#include <cstdint>

#include "config/config.hpp"

namespace dmls::campaign {

/// The replicates a campaign file asks for.
struct ReplicateSettings {
  int count = 1;                  ///< beds per bed configuration (campaign.replicates)
  bool random_placement = false;  ///< whether each replicate shifts the scan rectangle
  std::uint64_t seed = 1;         ///< campaign.seed
};

ReplicateSettings read_replicates(const config::Config& campaign);

/// The seed of replicate `replicate` (1-based): campaign.seed itself for the first, so that a
/// campaign without replicates pours the bed it always did; a SplitMix64 scramble of the seed and
/// the replicate for the others.
std::uint64_t replicate_seed(std::uint64_t campaign_seed, int replicate);

/// Replicate r's shift of the scan rectangle in x and y, as fractions of a hatch in [-1/2, 1/2):
/// the same fractions for every point (common random numbers), drawn from the replicate's seed.
std::pair<double, double> placement_fractions(std::uint64_t campaign_seed, int replicate);

/// Sets replicate `replicate`'s seed and, with random placement, its scan shift in the input of a
/// point (whose factors are already set). The shift is its fractions times the hatch, but at most
/// the margin either way, so the scan never leaves the bed.
void apply_replicate(config::Config& point, const ReplicateSettings& settings, int replicate);

}  // namespace dmls::campaign
