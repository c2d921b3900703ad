// Tests of RectangleWall (engine/walls/rectangle_wall.hpp): face from both sides, edges, corners.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "engine/walls/rectangle_wall.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::RectangleWall;
using dmls::engine::Vec3;
using dmls::engine::test::touch_is;
using dmls::engine::test::touches_of;

// Centre (1, 2, 3), 4 long in x and 2 in y: it covers x in [-1, 3], y in [1, 3], z = 3.
RectangleWall plate() {
  return RectangleWall({1, 2, 3}, {1, 0, 0}, {0, 1, 0}, 2, 1);
}

TEST(WallRectangle, FaceFromAbove) {
  const auto out = touches_of(plate(), {1.5, 2.5, 3.4}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1.5, 2.5, 3}, {0, 0, 1}, 0.4, RectangleWall::kFaceFeature));
}

TEST(WallRectangle, FaceFromBelowPushesDown) {
  const auto out = touches_of(plate(), {1.5, 2.5, 2.7}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1.5, 2.5, 3}, {0, 0, -1}, 0.3, RectangleWall::kFaceFeature));
}

TEST(WallRectangle, EdgeBeyondTheMaxU) {
  // 0.3 past the edge x = 3 and 0.4 above: a 3-4-5 triangle.
  const auto out = touches_of(plate(), {3.3, 2.5, 3.4}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {3, 2.5, 3}, {0.6, 0, 0.8}, 0.5, 2 + 3 * 1));
}

TEST(WallRectangle, CornerInThePlane) {
  const auto out = touches_of(plate(), {-1.3, 0.6, 3}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {-1, 1, 3}, {-0.6, -0.8, 0}, 0.5, 0));
}

TEST(WallRectangle, NoTouchBeyondReach) {
  EXPECT_EQ(touches_of(plate(), {3.3, 2.5, 3.4}, 0.49).count, 0);
}

TEST(WallRectangle, FaceEdgesAndCornersHaveNineDistinctIds) {
  std::set<std::uint32_t> ids;
  for (const double x : {-1.5, 1.0, 3.5}) {
    for (const double y : {0.5, 2.0, 3.5}) {
      const auto out = touches_of(plate(), {x, y, 3.2}, 2.0);
      ASSERT_EQ(out.count, 1);
      ids.insert(out.items[0].feature);
    }
  }
  EXPECT_EQ(ids.size(), 9u);
}

TEST(WallRectangle, RotatedPlateEdge) {
  // In the plane x = 0, spanning y and z in [-1, 1].
  const RectangleWall wall({0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 1, 1);
  const auto out = touches_of(wall, {0.5, 1.5, 0}, 1);
  ASSERT_EQ(out.count, 1);
  const double s = 1 / std::sqrt(2.0);
  EXPECT_TRUE(touch_is(out.items[0], {0, 1, 0}, {s, s, 0}, std::sqrt(0.5), 2 + 3 * 1));
}

TEST(WallRectangle, BadParametersAreRejected) {
  EXPECT_THROW(RectangleWall({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, 1, 1), std::invalid_argument);
  EXPECT_THROW(RectangleWall({0, 0, 0}, {1, 0, 0}, {0, 0, 0}, 1, 1), std::invalid_argument);
  EXPECT_THROW(RectangleWall({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 1), std::invalid_argument);
  EXPECT_THROW(RectangleWall({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1, -1), std::invalid_argument);
}

}  // namespace
