#pragma once
// The smallest particle a powder holds in practice, from its size keys: the one definition that
// the time step (which must resolve its collisions) and the rule that a recoated layer must hold
// powder both use.

#include <optional>
#include <string>

#include "config/config.hpp"

namespace dmls::config {

struct SmallestParticle {
  double diameter = 0.0;  ///< m
  std::string key;        ///< the key that sets it, for a refusal to point at
  std::string rule;       ///< how it follows from `key`, for the refusal's text
};

/// The smallest diameter of the powder's distribution: the mono diameter, the table's least,
/// three standard deviations below the mean (normal, lognormal), never below
/// powder.diameter_min; a tenth of the mean if that would be zero or less. Unset when a key it
/// needs is missing (the consistency rules report those) or the powder comes from a file.
std::optional<SmallestParticle> smallest_particle(const Config& c);

}  // namespace dmls::config
