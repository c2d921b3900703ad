// The owner ring of the one-thread force sweep: every pair's slot still holds that pair when its
// partner's gather reads it, however small the ring, and a short list keeps a slot per pair.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include "engine/neighbor_list.hpp"
#include "engine/pair_slots.hpp"

namespace dmls::engine {
namespace {

/// A long row of touching 20 um spheres, in an order (across the row first) that puts each
/// particle's partners along the row tens of indices ahead.
Particles row_of_spheres() {
  Particles p;
  for (int ix = 0; ix < 40; ++ix) {
    for (int iy = 0; iy < 5; ++iy) {
      for (int iz = 0; iz < 3; ++iz) {
        const Vec3 at{ix * 39e-6 + 1e-6 * ((iy + iz) % 3), iy * 39e-6,
                      iz * 39e-6 + 1e-6 * (ix % 2)};
        p.add({at, {}, {}, 20e-6, 7800.0, 0, 300.0});
      }
    }
  }
  return p;
}

/// Walks the sweep as DemSystem runs it (blocks of `block` particles in order, each clearing its
/// run of the ring and writing its pairs' slots; the gather of each batch once its blocks are
/// done) and checks that every pair read as the partner still holds what its owner wrote.
/// Returns the pairs read.
std::size_t expect_each_slot_read_before_taken(const NeighborList& list, const PairForces& slots,
                                               std::size_t block, std::size_t batch) {
  constexpr std::int64_t kCleared = -1;
  const std::size_t n = list.first.size() - 1;
  std::vector<std::int64_t> holds(slots.force.size(), kCleared);
  std::size_t read = 0;
  std::size_t gathered = 0;
  for (std::size_t begin = 0; begin < n; begin += block) {
    const std::size_t end = std::min(n, begin + block);
    for (std::uint32_t p = list.first[begin]; p < list.first[end]; ++p) {
      holds[p & (slots.ring_size - 1)] = kCleared;
    }
    for (std::uint32_t p = list.first[begin]; p < list.first[end]; ++p)
      holds[slots.ring_slot[p]] = p;
    if (end - gathered < batch && end < n) continue;
    for (std::size_t j = gathered; j < end; ++j) {
      for (std::uint32_t at = list.as_partner_first[j]; at < list.as_partner_first[j + 1]; ++at) {
        const std::uint32_t pair = list.as_partner_pair[at];
        EXPECT_EQ(slots.ring_slot_as_partner[at], slots.ring_slot[pair]);
        EXPECT_EQ(holds[slots.ring_slot[pair]], pair) << "pair " << pair << " of partner " << j;
        ++read;
      }
    }
    gathered = end;
  }
  return read;
}

TEST(PairSlots, ARingSlotIsReadBeforeALaterPairTakesIt) {
  const Particles p = row_of_spheres();
  NeighborList list(4e-6, 4e-6);
  list.build(p);
  PairForces slots;
  slots.reset(list, false, true);
  const std::size_t block = 4;
  const std::size_t batch = 8;
  slots.arrange(SlotOrder::owner_ring, list, batch, 32);
  ASSERT_GT(list.pairs(), 16 * slots.ring_size) << "the list must be long enough for a ring";
  EXPECT_EQ(slots.heat.size(), slots.force.size());

  std::set<std::uint32_t> far;
  for (std::uint32_t pair = 0; pair < list.pairs(); ++pair) {
    const std::uint32_t slot = slots.ring_slot[pair];
    if (slot < slots.ring_size) {
      EXPECT_EQ(slot, pair & (slots.ring_size - 1));
    } else {
      EXPECT_TRUE(far.insert(slot).second) << "a far pair's slot is its own";
    }
  }
  ASSERT_GT(far.size(), 0u) << "the row must have pairs beyond the ring";
  ASSERT_LT(far.size(), list.pairs() / 2) << "most pairs must stand in the ring";
  EXPECT_EQ(slots.force.size(), slots.ring_size + far.size());
  EXPECT_EQ(expect_each_slot_read_before_taken(list, slots, block, batch), list.pairs());
}

TEST(PairSlots, AShortListKeepsASlotPerPair) {
  const Particles p = row_of_spheres();
  NeighborList list(4e-6, 4e-6);
  list.build(p);
  PairForces slots;
  slots.reset(list, false, false);
  slots.arrange(SlotOrder::owner_ring, list, 8, 8192);
  ASSERT_GE(slots.ring_size, list.pairs());
  for (std::uint32_t pair = 0; pair < list.pairs(); ++pair) EXPECT_EQ(slots.ring_slot[pair], pair);
  EXPECT_TRUE(slots.heat.empty());

  slots.arrange(SlotOrder::by_partner, list, 8, 8192);
  EXPECT_EQ(slots.force.size(), list.pairs());
  EXPECT_TRUE(std::all_of(slots.force.begin(), slots.force.end(),
                          [](const Vec3& f) { return f == Vec3{}; }));
}

}  // namespace
}  // namespace dmls::engine
