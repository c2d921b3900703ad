// Tests of PlaneWall (engine/walls/plane_wall.hpp) against hand-computed distances.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/walls/plane_wall.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::PlaneWall;
using dmls::engine::Vec3;
using dmls::engine::test::touch_is;
using dmls::engine::test::touches_of;

TEST(WallPlane, TouchInFrontWithinReach) {
  const PlaneWall plane({0, 0, 1}, {0, 0, 2});  // normalised to +z
  const auto out = touches_of(plane, {3, -2, 1.4}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {3, -2, 1}, {0, 0, 1}, 0.4, 0));
}

TEST(WallPlane, NoTouchAtOrBeyondReach) {
  const PlaneWall plane({0, 0, 1}, {0, 0, 1});
  EXPECT_EQ(touches_of(plane, {0, 0, 1.5}, 0.5).count, 0);
  EXPECT_EQ(touches_of(plane, {0, 0, 2.0}, 0.5).count, 0);
  EXPECT_EQ(touches_of(plane, {0, 0, 1.49}, 0.5).count, 1);
}

TEST(WallPlane, CentreBehindThePlaneHasNegativeDistance) {
  const PlaneWall plane({0, 0, 1}, {0, 0, 1});
  const auto out = touches_of(plane, {0.5, 0.5, 0.7}, 0.1);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {0.5, 0.5, 1}, {0, 0, 1}, -0.3, 0));
}

TEST(WallPlane, TiltedPlane) {
  const PlaneWall plane({0, 0, 0}, {1, 1, 0});
  const auto out = touches_of(plane, {2, 0, 5}, 2);
  ASSERT_EQ(out.count, 1);
  const double s = 1 / std::sqrt(2.0);
  EXPECT_TRUE(touch_is(out.items[0], {1, -1, 5}, {s, s, 0}, std::sqrt(2.0), 0));
}

TEST(WallPlane, ZeroNormalIsRejected) {
  EXPECT_THROW(PlaneWall({0, 0, 0}, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
