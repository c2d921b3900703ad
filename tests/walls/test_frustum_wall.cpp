// Tests of FrustumWall (engine/walls/frustum_wall.hpp) and the pyramid hopper mesh
// (engine/walls/pyramid_hopper.hpp), against meridian-plane geometry done by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/walls/frustum_wall.hpp"
#include "engine/walls/pyramid_hopper.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::FrustumWall;
using dmls::engine::make_pyramid_hopper;
using dmls::engine::Vec3;
using dmls::engine::test::touch_is;
using dmls::engine::test::touches_of;

const double kHalfRoot2 = std::sqrt(0.5);

// Axis z through the origin; radius 1 at z = 0 widening to 2 at z = 1: the generating segment
// runs from (rho, z) = (1, 0) to (2, 1) at 45 degrees.
FrustumWall funnel() {
  return FrustumWall({0, 0, 0}, {0, 0, 1}, 1, 0, 2, 1);
}

TEST(WallFrustum, SurfaceFromInside) {
  // (rho, z) = (1, 0.5) projects onto the segment at (1.25, 0.25).
  const auto out = touches_of(funnel(), {1, 0, 0.5}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1.25, 0, 0.25}, {-kHalfRoot2, 0, kHalfRoot2},
                       std::sqrt(2.0) / 4, FrustumWall::kSurface));
}

TEST(WallFrustum, SurfaceAtAnotherAzimuth) {
  const auto out = touches_of(funnel(), {0, 1, 0.5}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {0, 1.25, 0.25}, {0, -kHalfRoot2, kHalfRoot2},
                       std::sqrt(2.0) / 4, FrustumWall::kSurface));
}

TEST(WallFrustum, BottomRimBelowTheOutlet) {
  const auto out = touches_of(funnel(), {0.5, 0, -1}, 1.2);
  ASSERT_EQ(out.count, 1);
  const double d = std::sqrt(1.25);
  EXPECT_TRUE(touch_is(out.items[0], {1, 0, 0}, {-0.5 / d, 0, -1 / d}, d, FrustumWall::kRim0));
}

TEST(WallFrustum, TopRimFromOutside) {
  const auto out = touches_of(funnel(), {2.5, 0, 1.5}, 1);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {2, 0, 1}, {kHalfRoot2, 0, kHalfRoot2}, std::sqrt(0.5),
                       FrustumWall::kRim1));
}

TEST(WallFrustum, SpilledParticleIsPushedOutwards) {
  // 0.2 outside the surface point (1.5, 0.5), along the outward normal (1, -1) / sqrt 2.
  const Vec3 centre{1.5 + 0.2 * kHalfRoot2, 0, 0.5 - 0.2 * kHalfRoot2};
  const auto out = touches_of(funnel(), centre, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1.5, 0, 0.5}, {kHalfRoot2, 0, -kHalfRoot2}, 0.2,
                       FrustumWall::kSurface, 1e-14));
}

TEST(WallFrustum, CentreOnTheAxis) {
  // From (rho, z) = (0, 0.5) the nearest point of the segment is its end (1, 0).
  const auto out = touches_of(funnel(), {0, 0, 0.5}, 2);
  ASSERT_EQ(out.count, 1);
  const auto& t = out.items[0];
  EXPECT_NEAR(t.distance, std::sqrt(1.25), 1e-14);
  EXPECT_NEAR(std::hypot(t.point.x, t.point.y), 1.0, 1e-14);
  EXPECT_NEAR(t.point.z, 0.0, 1e-14);
  EXPECT_EQ(t.feature, FrustumWall::kRim0);
}

TEST(WallFrustum, ClosedApex) {
  const FrustumWall cone({0, 0, 0}, {0, 0, 1}, 0, 0, 1, 1);
  const auto out = touches_of(cone, {0, 0, -0.5}, 1);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {0, 0, 0}, {0, 0, -1}, 0.5, FrustumWall::kRim0));
}

TEST(WallFrustum, NoTouchBeyondReach) {
  EXPECT_EQ(touches_of(funnel(), {1, 0, 0.5}, 0.35).count, 0);
}

TEST(WallFrustum, BadParametersAreRejected) {
  EXPECT_THROW(FrustumWall({0, 0, 0}, {0, 0, 1}, 1, 1, 2, 0), std::invalid_argument);
  EXPECT_THROW(FrustumWall({0, 0, 0}, {0, 0, 1}, -1, 0, 2, 1), std::invalid_argument);
  EXPECT_THROW(FrustumWall({0, 0, 0}, {0, 0, 1}, 0, 0, 0, 1), std::invalid_argument);
  EXPECT_THROW(FrustumWall({0, 0, 0}, {0, 0, 0}, 1, 0, 2, 1), std::invalid_argument);
}

// Top side 2 at z = 1, outlet side 1 at z = 0: the +x side is the plane x = 0.5 + 0.5 z.
TEST(WallPyramidHopper, ShapeAndTopology) {
  const auto hopper = make_pyramid_hopper(2, 1, 1, {0, 0, 0});
  EXPECT_EQ(hopper.triangle_count(), 8u);
  EXPECT_EQ(hopper.vertex_count(), 8u);
  EXPECT_EQ(hopper.edge_count(), 16u);  // 4 top, 4 bottom, 4 corners, 4 diagonals
  for (const Vec3& v : hopper.vertices()) {
    const double half = v.z == 0 ? 0.5 : 1.0;
    EXPECT_TRUE(v.z == 0 || v.z == 1);
    EXPECT_EQ(std::abs(v.x), half);
    EXPECT_EQ(std::abs(v.y), half);
  }
}

TEST(WallPyramidHopper, SideFace) {
  const auto hopper = make_pyramid_hopper(2, 1, 1, {0, 0, 0});
  const auto out = touches_of(hopper, {0.5, 0, 0.5}, 0.3);
  ASSERT_EQ(out.count, 1);
  const double s = std::sqrt(1.25);
  EXPECT_TRUE(touch_is(out.items[0], {0.7, 0, 0.4}, {-1 / s, 0, 0.5 / s}, 0.25 / s,
                       out.items[0].feature, 1e-14));
  EXPECT_LT(out.items[0].feature, hopper.triangle_count());
}

TEST(WallPyramidHopper, InnerCornerTouchesBothSides) {
  // Near the concave corner edge between the +x and +y sides, 0.15 / sqrt(1.25) from each.
  const auto hopper = make_pyramid_hopper(2, 1, 1, {1, 2, 3});
  const auto out = touches_of(hopper, Vec3{0.6, 0.6, 0.5} + Vec3{1, 2, 3}, 0.2);
  ASSERT_EQ(out.count, 2);
  const double s = std::sqrt(1.25);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(out.items[i].distance, 0.15 / s, 1e-14);
    EXPECT_LT(out.items[i].feature, hopper.triangle_count());
  }
  EXPECT_TRUE(dmls::engine::test::near(out.items[0].normal + out.items[1].normal,
                                       {-1 / s, -1 / s, 1 / s}, 1e-14));
}

TEST(WallPyramidHopper, BadSizesAreRejected) {
  EXPECT_THROW(make_pyramid_hopper(0, 1, 1, {}), std::invalid_argument);
  EXPECT_THROW(make_pyramid_hopper(2, 0, 1, {}), std::invalid_argument);
  EXPECT_THROW(make_pyramid_hopper(2, 1, -1, {}), std::invalid_argument);
}

}  // namespace
