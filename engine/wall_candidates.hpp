#pragma once
// Which particles each wall may touch before the lists are renewed, and the shear history of
// their contacts. The wall kernels scan a wall's candidates only: the particles within their
// radius plus the skin (and any extra reach) of it when the candidates were found. A moving wall
// renews its candidates, not the neighbour lists, when it has moved half the skin since; each
// renewal carries the contacts' history from the old candidates to the new ones.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"
#include "engine/vec3.hpp"
#include "engine/wall_contacts.hpp"
#include "engine/walls/wall.hpp"

namespace dmls::engine {

class WallCandidates {
 public:
  /// Finds every wall's candidates at `time` within each particle's radius plus `reach`, and
  /// carries the history over; `slots` maps the particles' new indices to their old ones (-1:
  /// new; empty: unchanged).
  void find(const std::vector<Wall>& walls, const Particles& p, double time, double reach,
            const std::vector<std::int64_t>& slots);
  /// Drops removed particles from every wall's candidates, renumbered, with their history:
  /// `kept[i]` is the index particle i had before the removal (ascending). The others stay
  /// candidates as long as they would have.
  void drop(const std::vector<std::int64_t>& kept);
  /// Whether a wall has moved more than half of `skin` since its candidates were found.
  bool moved_half_skin(const std::vector<Wall>& walls, double time, double skin) const;

  const std::vector<std::uint32_t>& of(std::size_t wall) const { return candidates_[wall]; }
  WallContacts& history(std::size_t wall) { return history_[wall]; }
  const WallContacts& history(std::size_t wall) const { return history_[wall]; }
  /// Ends a step in every wall's history (its contacts become the previous step's).
  void finish_step();
  /// Wall contacts at the last force evaluation.
  std::size_t active_contacts() const;

 private:
  void carry_history(const std::vector<Wall>& walls,
                     const std::vector<std::vector<std::uint32_t>>& old_candidates,
                     const std::vector<std::int64_t>& new_of_old);

  std::vector<std::vector<std::uint32_t>> candidates_;  ///< per wall, ascending particle index
  std::vector<Vec3> offsets_at_find_;                   ///< per wall
  std::vector<WallContacts> history_;                   ///< per wall, per candidate
};

}  // namespace dmls::engine
