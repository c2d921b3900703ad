// WallContacts: one wall's tangential history, per candidate, carried to new candidate lists.

#include <gtest/gtest.h>

#include "engine/wall_contacts.hpp"

namespace dmls::engine {
namespace {

TEST(WallContacts, AContactRecordedInAStepIsTheNextStepsHistoryThenEnds) {
  WallContacts history(3, 2);
  EXPECT_TRUE(history.record(1, 7, {1, 2, 3}));
  EXPECT_TRUE(history.record(1, 4, {4, 5, 6}));
  EXPECT_FALSE(history.record(1, 9, {7, 8, 9})) << "two slots per candidate";
  EXPECT_TRUE(history.previous(1, 7) == Vec3{}) << "not before the step is finished";
  history.finish_step();
  EXPECT_EQ(history.active(), 2u);
  EXPECT_TRUE(history.previous(1, 7) == (Vec3{1, 2, 3}));
  EXPECT_TRUE(history.previous(1, 4) == (Vec3{4, 5, 6}));
  EXPECT_TRUE(history.previous(0, 7) == Vec3{});
  EXPECT_TRUE(history.previous(1, 3) == Vec3{});
  EXPECT_TRUE(history.record(1, 4, {0, 0, 1}));
  history.finish_step();  // feature 7 did not recur: that contact has ended
  EXPECT_EQ(history.active(), 1u);
  EXPECT_TRUE(history.previous(1, 7) == Vec3{});
  EXPECT_TRUE(history.previous(1, 4) == (Vec3{0, 0, 1}));
}

TEST(WallContacts, TheHistoryFollowsItsParticlesIntoANewCandidateList) {
  // Candidates were particles 2, 5 and 8. The particles are renumbered (old -> new: 2 -> 6,
  // 5 -> gone, 8 -> 1) and the new candidates are particles 1, 3 and 6.
  WallContacts history(3, 1);
  ASSERT_TRUE(history.record(0, 0, {2, 0, 0}));
  ASSERT_TRUE(history.record(1, 0, {5, 0, 0}));
  ASSERT_TRUE(history.record(2, 0, {8, 0, 0}));
  history.finish_step();
  std::vector<std::int64_t> new_of_old(9, -1);
  new_of_old[2] = 6;
  new_of_old[8] = 1;
  new_of_old[3] = 3;
  const WallContacts next = history.carried({2, 5, 8}, {1, 3, 6}, new_of_old, 1);
  EXPECT_EQ(next.active(), 2u);
  EXPECT_TRUE(next.previous(0, 0) == (Vec3{8, 0, 0}));
  EXPECT_TRUE(next.previous(1, 0) == Vec3{}) << "particle 3 had no contact";
  EXPECT_TRUE(next.previous(2, 0) == (Vec3{2, 0, 0}));
}

TEST(WallContacts, AParticleThatIsNoLongerACandidateLosesItsHistory) {
  WallContacts history(2, 1);
  ASSERT_TRUE(history.record(0, 3, {1, 1, 1}));
  ASSERT_TRUE(history.record(1, 3, {2, 2, 2}));
  history.finish_step();
  const WallContacts next = history.carried({4, 9}, {9}, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 1);
  EXPECT_EQ(next.active(), 1u);
  EXPECT_TRUE(next.previous(0, 3) == (Vec3{2, 2, 2}));
}

}  // namespace
}  // namespace dmls::engine
