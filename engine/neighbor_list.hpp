#pragma once
// Verlet neighbour lists built from a cell grid, in two levels, with contact history that survives
// rebuilds.
//
// The candidate list holds every pair within r_i + r_j + skin; it is rebuilt from a cell grid when
// some particle has moved more than half the skin since the last build (cost O(N): cells of size
// 2 r_max + skin, 27-cell stencil). The kernels run on the near list, the candidates within
// r_i + r_j + near skin, re-selected from the candidates (a scan, no grid) when some particle has
// moved more than half the near skin since the last selection. A large skin keeps grid builds rare;
// a small near skin keeps the list the kernels scan every step short: in a settled bed only about
// 40 % of the candidates within a skin of one radius touch.
//
// Both are half lists in compressed-row form: particle i's partners j > i are
// partner[first[i] .. first[i+1]), ascending (owner[] holds the i of each slot). Each pair owns a
// slot for its tangential history, so every pair is evaluated once; the partner order
// (`as_partner_first`, `partner_position`, `as_partner_pair`) groups, for each particle, the pairs
// where it is the partner, ascending, so that each particle sums its own forces in a fixed order.
// Results are therefore bit-identical for any thread count, with no atomics, and do not depend on
// the near skin: the near list drops only pairs that do not touch.

#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace dmls::engine {

class NeighborList {
 public:
  /// `near_skin` is clamped to at most `skin`.
  NeighborList(double skin, double near_skin);

  /// Builds both lists for the particles' current positions. `previous_slot` maps each particle's
  /// current index to its index when the list was last built (-1 for new particles), so that the
  /// shear history of surviving pairs is carried over; empty means "same indices as before".
  void build(const Particles& particles, const std::vector<std::int64_t>& previous_slot = {});
  /// Re-selects the near list from the candidates (same particle indices), carrying the history;
  /// std::logic_error if the particles were added or removed since the last build.
  void select_near(const Particles& particles) { select_near(particles, {}); }
  /// Drops removed particles from both lists without a build: `kept[i]` is the index particle i
  /// had before the removal (ascending). Both lists stay those of the last build and selection,
  /// renumbered, with the near list's history: they still hold every pair that can touch until
  /// a kept particle moves half the skin or the near skin, as before the removal. One pass over
  /// each list and no distance test, where a selection tests every candidate and a build
  /// searches the cell grid.
  void drop(const Particles& particles, const std::vector<std::int64_t>& kept);

  /// Positions at the last build: the candidates are stale once a particle moved half the skin.
  const std::vector<Vec3>& built_positions() const { return built_positions_; }
  /// Positions at the last selection: the near list is stale once a particle moved half the near
  /// skin.
  const std::vector<Vec3>& selected_positions() const { return selected_positions_; }

  double skin() const { return skin_; }
  double near_skin() const { return near_skin_; }
  std::size_t pairs() const { return partner.size(); }  ///< in the near list
  std::size_t candidate_pairs() const { return candidate_partner_.size(); }
  std::size_t builds() const { return builds_; }
  std::size_t selections() const { return selections_; }

  /// Calls visit(i, j) for every candidate pair, i < j, in list order.
  template <class Visit>
  void for_each_candidate(Visit&& visit) const {
    for (std::uint32_t i = 0; i + 1 < candidate_first_.size(); ++i) {
      for (std::uint32_t c = candidate_first_[i]; c < candidate_first_[i + 1]; ++c) {
        visit(i, candidate_partner_[c]);
      }
    }
  }

  // The near list.
  std::vector<std::uint32_t> first;             ///< size N + 1
  std::vector<std::uint32_t> partner;           ///< size P
  std::vector<std::uint32_t> owner;             ///< size P: the particle i of each pair
  std::vector<Vec3> shear;                      ///< size P, tangential history of each pair
  std::vector<std::uint32_t> as_partner_first;  ///< size N + 1
  /// size P: where each pair stands in the partner order, in which particle k's pairs as the
  /// partner are as_partner_first[k] .. as_partner_first[k+1], ascending by pair slot (so by
  /// owner); as_partner_pair is its inverse, the pair slot at each place of the partner order.
  std::vector<std::uint32_t> partner_position;
  std::vector<std::uint32_t> as_partner_pair;

 private:
  void find_candidates(const Particles& particles);
  void select_near(const Particles& particles, const std::vector<std::int64_t>& previous_slot);
  void index_partners(std::size_t count);
  void carry_history(const std::vector<std::uint32_t>& old_first,
                     const std::vector<std::uint32_t>& old_partner,
                     const std::vector<Vec3>& old_shear,
                     const std::vector<std::int64_t>& previous_slot);

  double skin_;
  double near_skin_;
  std::size_t builds_ = 0;
  std::size_t selections_ = 0;
  std::vector<std::uint32_t> candidate_first_;
  std::vector<std::uint32_t> candidate_partner_;
  std::vector<Vec3> built_positions_;
  std::vector<Vec3> selected_positions_;
  // Scratch of the builds, kept for its capacity: each thread's candidates, and the points'
  // centres and radii in the cell grid's order.
  std::vector<std::vector<std::uint32_t>> thread_partners_;
  std::vector<Vec3> member_position_;
  std::vector<double> member_radius_;
};

}  // namespace dmls::engine
