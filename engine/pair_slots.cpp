#include "engine/pair_slots.hpp"

#include <algorithm>
#include <bit>

namespace dmls::engine {

void PairForces::reset(const NeighborList& list, bool with_rolling, bool with_heat) {
  const std::size_t pairs = list.shear.size();
  touching.resize(pairs);
  for (std::size_t p = 0; p < pairs; ++p) touching[p] = norm2(list.shear[p]) > 0.0 ? 1 : 0;
  rolling_ = with_rolling;
  heat_ = with_heat;
  arranged_ = false;
  own_rolling.resize(with_rolling ? list.first.size() - 1 : 0);
}

void PairForces::arrange(SlotOrder wanted, const NeighborList& list, std::size_t batch,
                         std::size_t ring_slots) {
  if (arranged_ && order == wanted) return;
  const std::size_t slots =
      wanted == SlotOrder::owner_ring ? place_in_ring(list, batch, ring_slots) : list.shear.size();
  force.assign(slots, Vec3{});
  lever.assign(slots, Vec3{});
  rolling.assign(rolling_ ? slots : 0, Vec3{});
  heat.assign(heat_ ? slots : 0, 0.0);
  order = wanted;
  arranged_ = true;
}

std::size_t PairForces::place_in_ring(const NeighborList& list, std::size_t batch,
                                      std::size_t ring_slots) {
  // Particle j is gathered right after the pairs of every particle below
  // e(j) = min(N, batch (floor(j / batch) + 1)) are written, so pair p, whose partner is j, may
  // stand at p mod R when first[e(j)] - p <= R: the pairs written between p and j's gather are
  // fewer than R. A block clears its run of the ring at once, so the ring holds at least a
  // batch's run.
  const std::size_t n = list.first.size() - 1;
  const std::size_t pairs = list.shear.size();
  ring_size = pairs <= kWholeListRings * ring_slots ? std::bit_ceil(std::max<std::size_t>(pairs, 1))
                                                    : ring_slots;
  for (std::size_t begin = 0; begin < n; begin += batch) {
    const std::size_t end = std::min(n, begin + batch);
    ring_size = std::max<std::size_t>(
        ring_size, std::bit_ceil(std::size_t{list.first[end] - list.first[begin]}));
  }
  // The far pairs are marked first, then numbered in list order after the ring.
  constexpr std::uint32_t kFar = ~std::uint32_t{0};
  const std::uint32_t mask = static_cast<std::uint32_t>(ring_size - 1);
  ring_slot.resize(pairs);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t e = std::min(n, batch * (j / batch + 1));
    for (std::uint32_t at = list.as_partner_first[j]; at < list.as_partner_first[j + 1]; ++at) {
      const std::uint32_t p = list.as_partner_pair[at];
      ring_slot[p] = list.first[e] - p > ring_size ? kFar : p & mask;
    }
  }
  auto next = static_cast<std::uint32_t>(ring_size);
  for (std::uint32_t& slot : ring_slot) {
    if (slot == kFar) slot = next++;
  }
  ring_slot_as_partner.resize(pairs);
  for (std::size_t at = 0; at < pairs; ++at) {
    ring_slot_as_partner[at] = ring_slot[list.as_partner_pair[at]];
  }
  return next;
}

}  // namespace dmls::engine
