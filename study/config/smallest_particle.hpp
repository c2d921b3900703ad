#pragma once
// The smallest particles of a powder, from its size keys, in one place: the least diameter the
// time step must resolve, and the least the distribution can hold at all, which a recoated layer
// must not be thinner than.

#include <optional>
#include <string>

#include "config/config.hpp"

namespace dmls::config {

struct SmallestParticle {
  /// The smallest diameter the powder holds in practice (the time step resolves its collisions):
  /// the mono diameter, the table's least, three standard deviations below a normal or lognormal
  /// mean, never below powder.diameter_min; a tenth of the mean if that would be zero or less.
  double typical = 0.0;
  /// The least diameter the distribution can hold at all, where it has one: the mono diameter,
  /// the table's least, powder.diameter_min; a normal or lognormal without it has none.
  std::optional<double> bound;
  std::string bound_key;  ///< the key that sets `bound`, for a refusal to point at
};

/// Unset when the powder comes from a file or a key the distribution needs is missing (the
/// consistency rules report those).
std::optional<SmallestParticle> smallest_particle(const Config& c);

}  // namespace dmls::config
