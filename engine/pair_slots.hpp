#pragma once
// Where the pair kernel leaves each pair's results for the gather: PairForces and its two slot
// orders, one for a single thread sweeping the particles in order, one for a team.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/neighbor_list.hpp"
#include "engine/vec3.hpp"

namespace dmls::engine {

/// How a pair's results are placed in PairForces' slot arrays.
///
/// In the owner ring, for one thread sweeping the particles in order (DemSystem: the pair blocks
/// in order, the gather of each batch of particles once its blocks are done): pair p at p mod
/// the ring's size (DemSettings::pair_ring_slots) when the partner's gather reads it before the
/// pairs a ring later are written; the few others ("far" pairs: their partners lie far ahead in the
/// spatial order) after the ring, one slot each. A block writes one contiguous run and the ring
/// stays in the core's cache, where one slot per pair was written to memory and read from it
/// again each step (on beds larger than the last-level cache, most of the store's and the
/// gather's time).
///
/// By partner, for a team running the pair kernel, then the gather: one slot per pair in the
/// partner order (NeighborList::partner_position), so that each particle's gather reads one
/// contiguous run, and a thread's blocks write mostly the runs of its own share's particles.
enum class SlotOrder { owner_ring, by_partner };

/// What the pair kernel leaves behind. Per pair, in the slot order `order` says: the force on
/// the lower-index particle i, the lever n x F_t from which both torques follow (-r_i lever on i,
/// -r_j lever on j), the rolling torque when the model has one and the heat flow into i with
/// conduction. Pairs not in contact hold zeros, so the gather adds them without testing: a slot
/// of its own keeps its zero from one evaluation to the next (the kernel clears the slot of a
/// contact that ends), and each block clears its run of the ring before storing its contacts.
/// The sums over the pairs where a particle is the lower index ("own" pairs) are made by the
/// pair kernel while they are in cache, in the particle's own force, torque (the lever sum,
/// scaled by the radius in the gather) and heat flow, and in `own_rolling`; the gather then only
/// visits the pairs where it is the partner.
struct PairForces {
  /// A list of up to this many rings' pairs keeps one slot per pair in the owner order (the
  /// ring is the whole list, in cache anyway, and no block need clear its run).
  static constexpr std::size_t kWholeListRings = 16;

  std::vector<std::uint8_t> touching;  ///< per pair (list order)
  std::vector<Vec3> force;
  std::vector<Vec3> lever;
  std::vector<Vec3> rolling;  ///< empty unless the model has rolling resistance
  std::vector<double> heat;   ///< W into i; empty unless heat is conducted
  SlotOrder order = SlotOrder::owner_ring;
  /// In the owner ring (by partner, a pair's slot is NeighborList::partner_position): per pair,
  /// its slot; per place of the partner order, the slot there; the ring's size (as asked, or the
  /// whole list's for a short list, more where a batch's run is longer).
  std::vector<std::uint32_t> ring_slot;
  std::vector<std::uint32_t> ring_slot_as_partner;
  std::size_t ring_size = 0;

  std::vector<Vec3> own_rolling;  ///< per particle; empty unless the model has rolling resistance

  /// For the near list of `list`, just built or selected: pairs with carried history marked
  /// touching so that the kernel clears it if the contact has ended; the slots are made by the
  /// next arrange.
  void reset(const NeighborList& list, bool with_rolling, bool with_heat);

  /// Makes zeroed slots in the order `wanted`, unless they are in it since the last reset; for
  /// the owner ring, a ring of `ring_slots` (a power of two) for a sweep that gathers the
  /// particles in batches of `batch` (a multiple of the pair kernel's block). The slots carry
  /// nothing from one order to the other: the next evaluation writes every contact's slot, and
  /// the others must hold zeros.
  void arrange(SlotOrder wanted, const NeighborList& list, std::size_t batch,
               std::size_t ring_slots);

  /// Each pair's slot, in the order `in`: `ring_slot` in the owner ring,
  /// NeighborList::partner_position by partner.
  template <SlotOrder in>
  const std::uint32_t* slot_of_pair(const NeighborList& list) const {
    return in == SlotOrder::owner_ring ? ring_slot.data() : list.partner_position.data();
  }

 private:
  /// Fills ring_slot, ring_slot_as_partner and ring_size; returns the number of slots (the ring
  /// and the far pairs' own).
  std::size_t place_in_ring(const NeighborList& list, std::size_t batch, std::size_t ring_slots);

  bool rolling_ = false;
  bool heat_ = false;
  bool arranged_ = false;
};

}  // namespace dmls::engine
