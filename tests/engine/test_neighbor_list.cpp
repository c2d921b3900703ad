// The two-level neighbour list: the near list is exactly the candidates within the near reach,
// after a build and after a re-selection, and it keeps the history of the pairs it keeps.

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "engine/neighbor_list.hpp"

namespace dmls::engine {
namespace {

/// A polydisperse cloud with pairs at every gap from overlapping to beyond the skin.
Particles cloud() {
  Particles p;
  for (int ix = 0; ix < 12; ++ix) {
    for (int iy = 0; iy < 12; ++iy) {
      for (int iz = 0; iz < 4; ++iz) {
        const double radius = (10.0 + 3.0 * ((ix + 2 * iy + 3 * iz) % 4)) * 1e-6;
        const Vec3 at{ix * 29e-6 + 1e-6 * (iy % 3), iy * 29e-6 + 1e-6 * (iz % 2), iz * 29e-6};
        p.add({at, {}, {}, radius, 7800.0, 0, 300.0});
      }
    }
  }
  return p;
}

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet brute_force(const Particles& p, double skin) {
  PairSet pairs;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (norm2(p.position[i] - p.position[j]) < reach * reach) pairs.insert({i, j});
    }
  }
  return pairs;
}

PairSet near_pairs(const NeighborList& list) {
  PairSet pairs;
  const std::set<std::uint32_t> slots(list.as_partner_pair.begin(), list.as_partner_pair.end());
  EXPECT_EQ(slots.size(), list.pairs()) << "the partner order is a permutation";
  for (std::uint32_t i = 0; i + 1 < list.first.size(); ++i) {
    for (std::uint32_t s = list.first[i]; s < list.first[i + 1]; ++s) {
      EXPECT_EQ(list.owner[s], i);
      pairs.insert({i, list.partner[s]});
    }
  }
  // Particle j's run of the partner order holds its pairs as the partner, ascending.
  for (std::uint32_t j = 0; j + 1 < list.as_partner_first.size(); ++j) {
    for (std::uint32_t at = list.as_partner_first[j]; at < list.as_partner_first[j + 1]; ++at) {
      EXPECT_EQ(list.partner[list.as_partner_pair[at]], j);
      EXPECT_EQ(list.partner_position[list.as_partner_pair[at]], at);
      if (at > list.as_partner_first[j]) {
        EXPECT_LT(list.as_partner_pair[at - 1], list.as_partner_pair[at]);
      }
    }
  }
  return pairs;
}

PairSet candidate_pairs(const NeighborList& list) {
  PairSet pairs;
  list.for_each_candidate([&](std::uint32_t i, std::uint32_t j) { pairs.insert({i, j}); });
  return pairs;
}

TEST(NeighborList, TheNearListIsTheCandidatesWithinTheNearReach) {
  Particles p = cloud();
  NeighborList list(8e-6, 2e-6);
  list.build(p);
  EXPECT_EQ(candidate_pairs(list), brute_force(p, 8e-6));
  EXPECT_EQ(near_pairs(list), brute_force(p, 2e-6));
  ASSERT_LT(list.pairs(), list.candidate_pairs()) << "the cloud must test the selection";

  // Move every particle by less than half the skin: a re-selection sees the new gaps.
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] += Vec3{i % 2 ? 3.5e-6 : -3.5e-6, 0.0, i % 3 ? 1e-6 : 0.0};
  }
  list.select_near(p);
  EXPECT_EQ(near_pairs(list), brute_force(p, 2e-6));
  EXPECT_EQ(list.selections(), 2u);
  EXPECT_EQ(list.builds(), 1u);
}

TEST(NeighborList, ASelectionKeepsTheHistoryOfThePairsItKeeps) {
  const Particles p = cloud();
  NeighborList list(8e-6, 2e-6);
  list.build(p);
  for (std::size_t s = 0; s < list.pairs(); ++s) {
    list.shear[s] = {1e-9 * list.owner[s], 1e-9 * list.partner[s], 0.0};
  }
  list.select_near(p);
  ASSERT_GT(list.pairs(), 0u);
  for (std::size_t s = 0; s < list.pairs(); ++s) {
    EXPECT_TRUE(list.shear[s] == (Vec3{1e-9 * list.owner[s], 1e-9 * list.partner[s], 0.0}));
  }
}

TEST(NeighborList, ASelectionForOtherParticlesThanTheBuildIsRefused) {
  Particles p = cloud();
  NeighborList list(8e-6, 2e-6);
  EXPECT_THROW(list.select_near(p), std::logic_error);
  list.build(p);
  p.add({{1e-3, 1e-3, 1e-3}, {}, {}, 10e-6, 7800.0, 0, 300.0});
  EXPECT_THROW(list.select_near(p), std::logic_error);
}

TEST(NeighborList, ADropIsTheLastBuildAndSelectionOfTheKeptParticlesWithTheirHistory) {
  Particles p = cloud();
  NeighborList list(8e-6, 2e-6);
  list.build(p);
  // History tagged by the particles' ids (their indices now), to find it after renumbering.
  for (std::size_t s = 0; s < list.pairs(); ++s) {
    list.shear[s] = {1e-9 * static_cast<double>(p.id[list.owner[s]]),
                     1e-9 * static_cast<double>(p.id[list.partner[s]]), 0.0};
  }
  // Every third particle leaves; the rest move by less than half the near skin, so both lists
  // still hold every pair that can touch.
  std::vector<bool> keep(p.size());
  std::vector<std::int64_t> kept;
  for (std::size_t i = 0; i < p.size(); ++i) {
    keep[i] = i % 3 != 1;
    if (keep[i]) kept.push_back(static_cast<std::int64_t>(i));
  }
  p.keep_only(keep);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] += Vec3{i % 2 ? 0.5e-6 : -0.5e-6, 0.0, 0.0};
  }
  list.drop(p, kept);

  // Both lists: those of the build among the kept particles, renumbered.
  Particles at_build = cloud();
  at_build.keep_only(keep);
  EXPECT_EQ(candidate_pairs(list), brute_force(at_build, 8e-6));
  EXPECT_EQ(near_pairs(list), brute_force(at_build, 2e-6));
  EXPECT_EQ(list.builds(), 1u) << "a drop is not a build";
  EXPECT_EQ(list.selections(), 1u) << "nor a selection";
  ASSERT_EQ(list.built_positions().size(), p.size());
  ASSERT_EQ(list.selected_positions().size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(list.built_positions()[i] == at_build.position[i]);
    EXPECT_TRUE(list.selected_positions()[i] == at_build.position[i]);
  }
  ASSERT_GT(list.pairs(), 10u);
  for (std::size_t s = 0; s < list.pairs(); ++s) {
    const Vec3 tag{1e-9 * static_cast<double>(p.id[list.owner[s]]),
                   1e-9 * static_cast<double>(p.id[list.partner[s]]), 0.0};
    EXPECT_TRUE(list.shear[s] == tag) << "pair slot " << s;
  }
  EXPECT_THROW(list.drop(p, {0, 1}), std::logic_error);
}

TEST(NeighborList, ANearSkinLargerThanTheSkinIsTheSkin) {
  const NeighborList list(5e-6, 9e-6);
  EXPECT_EQ(list.near_skin(), 5e-6);
}

}  // namespace
}  // namespace dmls::engine
