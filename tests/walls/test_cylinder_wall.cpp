// Tests of CylinderWall (engine/walls/cylinder_wall.hpp): open tube container and solid obstacle.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/walls/cylinder_wall.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::Containment;
using dmls::engine::CylinderWall;
using dmls::engine::Vec3;
using dmls::engine::test::touch_is;
using dmls::engine::test::touches_of;

// Axis through (1, 1, 0) along z (given unnormalised), radius 1, from z = 0 to z = 2.
CylinderWall cylinder(Containment role) {
  return CylinderWall({1, 1, 0}, {0, 0, 2}, 1, 0, 2, role);
}

TEST(WallCylinderContainer, LateralSurfaceFromInside) {
  const auto out = touches_of(cylinder(Containment::container), {1.7, 1, 1}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1, 1}, {-1, 0, 0}, 0.3, CylinderWall::kLateral));
}

TEST(WallCylinderContainer, LateralSurfaceAtAnotherAzimuth) {
  // rho = 0.8 along the radial direction (0.6, 0.8).
  const auto out = touches_of(cylinder(Containment::container), {1.48, 1.64, 1.5}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(
      touch_is(out.items[0], {1.6, 1.8, 1.5}, {-0.6, -0.8, 0}, 0.2, CylinderWall::kLateral));
}

TEST(WallCylinderContainer, TopRimFromInsideAboveTheTube) {
  const auto out = touches_of(cylinder(Containment::container), {1.7, 1, 2.4}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1, 2}, {-0.6, 0, 0.8}, 0.5, CylinderWall::kRim1));
}

TEST(WallCylinderContainer, OutsideOfTheTubeIsPushedOutwards) {
  const auto out = touches_of(cylinder(Containment::container), {2.2, 1, 1}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1, 1}, {1, 0, 0}, 0.2, CylinderWall::kLateral));
}

TEST(WallCylinderContainer, CentreOnTheAxisGetsADeterministicDirection) {
  const Vec3 centre{1, 1, 1};
  const auto out = touches_of(cylinder(Containment::container), centre, 1.5);
  ASSERT_EQ(out.count, 1);
  const auto& t = out.items[0];
  EXPECT_NEAR(t.distance, 1.0, 1e-14);
  EXPECT_NEAR(t.point.z, 1.0, 1e-14);
  EXPECT_NEAR(std::hypot(t.point.x - 1, t.point.y - 1), 1.0, 1e-14);
  EXPECT_TRUE(dmls::engine::test::near(t.normal, centre - t.point, 1e-14));
  EXPECT_EQ(t.feature, CylinderWall::kLateral);
}

TEST(WallCylinderObstacle, LateralSurface) {
  const auto out = touches_of(cylinder(Containment::obstacle), {2.3, 1, 1}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1, 1}, {1, 0, 0}, 0.3, CylinderWall::kLateral));
}

TEST(WallCylinderObstacle, TopCap) {
  const auto out = touches_of(cylinder(Containment::obstacle), {1.5, 1, 2.3}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1.5, 1, 2}, {0, 0, 1}, 0.3, CylinderWall::kCap1));
}

TEST(WallCylinderObstacle, BottomRim) {
  const auto out = touches_of(cylinder(Containment::obstacle), {2.3, 1, -0.4}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1, 0}, {0.6, 0, -0.8}, 0.5, CylinderWall::kRim0));
}

TEST(WallCylinderObstacle, CentreInsideLeavesThroughTheNearestSurface) {
  const CylinderWall solid = cylinder(Containment::obstacle);
  auto out = touches_of(solid, {1.9, 1, 1}, 0.05);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 1, 1}, {1, 0, 0}, -0.1, CylinderWall::kLateral));
  out = touches_of(solid, {1.2, 1, 1.95}, 0.05);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1.2, 1, 2}, {0, 0, 1}, -0.05, CylinderWall::kCap1));
}

TEST(WallCylinder, BadParametersAreRejected) {
  const auto make = [](Vec3 axis, double radius, double a0, double a1) {
    return CylinderWall({0, 0, 0}, axis, radius, a0, a1, Containment::container);
  };
  EXPECT_THROW(make({0, 0, 0}, 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(make({0, 0, 1}, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(make({0, 0, 1}, 1, 1, 1), std::invalid_argument);
}

}  // namespace
