#pragma once
// Verlet neighbour lists built from a cell grid, with contact history that survives rebuilds.
//
// The list is a half list in compressed-row form: particle i's partners j > i are
// partner[first[i] .. first[i+1]), ascending, each within r_i + r_j + skin (owner[] holds the i of
// each slot). Each pair owns a slot for its tangential history, so every pair is evaluated once;
// the partner order (`as_partner_first`, `partner_position`) groups, for each particle, the pairs
// where it is the partner, ascending, so that each particle sums its own forces in a fixed order.
// Results are therefore bit-identical for any thread count, with no atomics.
//
// The list is rebuilt when some particle has moved more than half the skin since the last build;
// the cost of a build is O(N) (cells of size 2 r_max + skin, 27-cell stencil).

#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace dmls::engine {

class NeighborList {
 public:
  explicit NeighborList(double skin) : skin_(skin) {}

  /// Builds the list for the particles' current positions. `previous_slot` maps each particle's
  /// current index to its index when the list was last built (-1 for new particles), so that the
  /// shear history of surviving pairs is carried over; empty means "same indices as before".
  void build(const Particles& particles, const std::vector<std::int64_t>& previous_slot = {});

  /// Positions at the last build: the list is stale once a particle moved half the skin away.
  const std::vector<Vec3>& built_positions() const { return built_positions_; }

  double skin() const { return skin_; }
  std::size_t pairs() const { return partner.size(); }
  std::size_t builds() const { return builds_; }

  std::vector<std::uint32_t> first;             ///< size N + 1
  std::vector<std::uint32_t> partner;           ///< size P
  std::vector<std::uint32_t> owner;             ///< size P: the particle i of each pair
  std::vector<Vec3> shear;                      ///< size P, tangential history of each pair
  std::vector<std::uint32_t> as_partner_first;  ///< size N + 1
  /// size P: where each pair stands in the partner order, in which particle k's pairs as the
  /// partner are as_partner_first[k] .. as_partner_first[k+1], ascending by pair slot.
  std::vector<std::uint32_t> partner_position;

 private:
  void find_pairs(const Particles& particles);
  void index_partners(std::size_t count);
  void carry_history(const std::vector<std::uint32_t>& old_first,
                     const std::vector<std::uint32_t>& old_partner,
                     const std::vector<Vec3>& old_shear,
                     const std::vector<std::int64_t>& previous_slot);

  double skin_;
  std::size_t builds_ = 0;
  std::vector<Vec3> built_positions_;
};

}  // namespace dmls::engine
