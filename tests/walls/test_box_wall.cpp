// Tests of BoxWall (engine/walls/box_wall.hpp) as a container and as an obstacle.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "engine/walls/box_wall.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::BoxWall;
using dmls::engine::Containment;
using dmls::engine::Vec3;
using dmls::engine::test::touch_is;
using dmls::engine::test::touches_of;

// Face ids by hand: side_x + 3 side_y + 9 side_z, side 0 min / 1 between / 2 max.
constexpr std::uint32_t kMinX = 0 + 3 + 9;
constexpr std::uint32_t kMaxX = 2 + 3 + 9;
constexpr std::uint32_t kMinY = 1 + 0 + 9;
constexpr std::uint32_t kMaxZ = 1 + 3 + 18;

BoxWall box(Containment role) {
  return BoxWall({0, 0, 0}, {2, 3, 4}, role);
}

TEST(WallBoxContainer, OneFaceNearTheWall) {
  const auto out = touches_of(box(Containment::container), {0.2, 1.5, 2}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {0, 1.5, 2}, {1, 0, 0}, 0.2, kMinX));
}

TEST(WallBoxContainer, CornerGivesThreeInwardFaces) {
  const auto out = touches_of(box(Containment::container), {0.1, 0.2, 3.7}, 0.5);
  ASSERT_EQ(out.count, 3);
  EXPECT_TRUE(touch_is(out.items[0], {0, 0.2, 3.7}, {1, 0, 0}, 0.1, kMinX));
  EXPECT_TRUE(touch_is(out.items[1], {0.1, 0, 3.7}, {0, 1, 0}, 0.2, kMinY));
  EXPECT_TRUE(touch_is(out.items[2], {0.1, 0.2, 4}, {0, 0, -1}, 0.3, kMaxZ, 1e-12));
}

TEST(WallBoxContainer, EscapedCentreIsPushedBackIn) {
  const auto out = touches_of(box(Containment::container), {-0.1, 1.5, 2}, 0.05);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {0, 1.5, 2}, {1, 0, 0}, -0.1, kMinX));
}

TEST(WallBoxContainer, SmallBoxAllSixFaces) {
  const BoxWall cube({0, 0, 0}, {1, 1, 1}, Containment::container);
  const auto out = touches_of(cube, {0.5, 0.5, 0.5}, 0.6);
  ASSERT_EQ(out.count, 6);
  std::set<std::uint32_t> ids;
  for (int i = 0; i < out.count; ++i) {
    EXPECT_DOUBLE_EQ(out.items[i].distance, 0.5);
    ids.insert(out.items[i].feature);
  }
  EXPECT_EQ(ids, (std::set<std::uint32_t>{4, 10, 12, 14, 16, 22}));
}

TEST(WallBoxObstacle, Face) {
  const auto out = touches_of(box(Containment::obstacle), {2.3, 1, 1}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1, 1}, {1, 0, 0}, 0.3, kMaxX));
}

TEST(WallBoxObstacle, Edge) {
  const auto out = touches_of(box(Containment::obstacle), {2.3, 3.4, 1}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 3, 1}, {0.6, 0.8, 0}, 0.5, 2 + 6 + 9));
}

TEST(WallBoxObstacle, Corner) {
  const auto out = touches_of(box(Containment::obstacle), {-0.2, -0.2, -0.1}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {0, 0, 0}, {-2.0 / 3, -2.0 / 3, -1.0 / 3}, 0.3, 0));
}

TEST(WallBoxObstacle, CentreInsideLeavesThroughTheNearestFace) {
  const auto out = touches_of(box(Containment::obstacle), {1.9, 1.5, 2}, 0.05);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1.5, 2}, {1, 0, 0}, -0.1, kMaxX));
}

TEST(WallBoxObstacle, NoTouchBeyondReach) {
  EXPECT_EQ(touches_of(box(Containment::obstacle), {2.3, 3.4, 1}, 0.49).count, 0);
}

TEST(WallBoxObstacle, TwentySixDistinctFeatures) {
  std::set<std::uint32_t> ids;
  for (const double x : {-1.0, 1.0, 3.0}) {
    for (const double y : {-1.0, 1.5, 4.0}) {
      for (const double z : {-1.0, 2.0, 5.0}) {
        if (x == 1.0 && y == 1.5 && z == 2.0) continue;
        const auto out = touches_of(box(Containment::obstacle), {x, y, z}, 2.0);
        ASSERT_EQ(out.count, 1);
        ids.insert(out.items[0].feature);
      }
    }
  }
  EXPECT_EQ(ids.size(), 26u);
  EXPECT_EQ(ids.count(13), 0u);
}

TEST(WallBox, ZeroOrNegativeThicknessIsRejected) {
  try {
    BoxWall({0, 0, 0}, {1, 0, 1}, Containment::container);
    FAIL() << "a flat box was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thickness along y"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BoxWall({0, 0, 0}, {1, 1, -1}, Containment::obstacle), std::invalid_argument);
}

}  // namespace
