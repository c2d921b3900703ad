// Tests of Wall (engine/walls/wall.hpp): motion, removal and dispatch to the geometry.

#include <gtest/gtest.h>

#include <limits>
#include <type_traits>

#include "engine/walls/wall.hpp"
#include "walls/mesh_shapes.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::BoxWall;
using dmls::engine::Containment;
using dmls::engine::PlaneWall;
using dmls::engine::RectangleWall;
using dmls::engine::TriangleMesh;
using dmls::engine::Vec3;
using dmls::engine::visit_geometry;
using dmls::engine::Wall;
using dmls::engine::WallTouches;
using dmls::engine::test::near;

/// The touches of a wall at time t, as a kernel computes them: in the geometry's frame.
WallTouches touches_at(const Wall& wall, double t, const Vec3& centre, double reach) {
  WallTouches out;
  visit_geometry(wall, [&](const auto& g) { g.touch(centre - wall.translation(t), reach, out); });
  return out;
}

TEST(WallMotion, RecoaterBladeTranslatesAtConstantVelocity) {
  // A blade in the plane x = 0 moving along +x at 0.1 m/s.
  const Wall blade{.geometry = RectangleWall({0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 1, 1),
                   .velocity = {0.1, 0, 0}};
  EXPECT_TRUE(near(blade.translation(0), {0, 0, 0}, 0));
  EXPECT_TRUE(near(blade.translation(2.5), {0.25, 0, 0}, 1e-15));
  EXPECT_TRUE(near(blade.velocity_at({3, 4, 5}), {0.1, 0, 0}, 0));
  const auto out = touches_at(blade, 2.0, {0.5, 0, 0}, 0.5);
  ASSERT_EQ(out.count, 1);
  EXPECT_NEAR(out.items[0].distance, 0.3, 1e-15);
  EXPECT_TRUE(near(out.items[0].normal, {1, 0, 0}, 0));
}

TEST(WallMotion, GateIsRemovedAtItsRemovalTime) {
  Wall gate{.geometry = PlaneWall({0, 0, 0}, {0, 0, 1})};
  EXPECT_TRUE(gate.active(std::numeric_limits<double>::max()));
  gate.removal_time = 1.0;
  EXPECT_TRUE(gate.active(0.999));
  EXPECT_FALSE(gate.active(1.0));
  EXPECT_FALSE(gate.active(5.0));
}

TEST(WallMotion, VisitReachesTheConcreteGeometry) {
  const Wall box{.geometry = BoxWall({0, 0, 0}, {1, 1, 1}, Containment::obstacle), .material = 3};
  EXPECT_EQ(box.material, 3);
  const bool is_box = visit_geometry(
      box, [](const auto& g) { return std::is_same_v<std::decay_t<decltype(g)>, BoxWall>; });
  EXPECT_TRUE(is_box);
}

TEST(WallMotion, MovingMeshMatchesAMeshBuiltInPlace) {
  const Vec3 offset{0.3, -0.2, 0.7};
  auto moved_corners = dmls::engine::test::unit_cube();
  for (Vec3& c : moved_corners) c += offset;
  const TriangleMesh in_place(moved_corners, "moved cube");
  const Wall moving{.geometry = TriangleMesh(dmls::engine::test::unit_cube(), "cube"),
                    .velocity = offset};
  for (const Vec3 centre : {Vec3{1.6, 0.2, 1.2}, Vec3{1.5, 1.0, 2.0}, Vec3{0.5, 0.3, 1.0}}) {
    WallTouches expected;
    ASSERT_TRUE(in_place.touch(centre, 0.6, expected));
    const auto out = touches_at(moving, 1.0, centre, 0.6);
    ASSERT_EQ(out.count, expected.count);
    for (int i = 0; i < out.count; ++i) {
      EXPECT_NEAR(out.items[i].distance, expected.items[i].distance, 1e-14);
      EXPECT_TRUE(near(out.items[i].normal, expected.items[i].normal, 1e-14));
      EXPECT_TRUE(near(out.items[i].point + offset, expected.items[i].point, 1e-14));
      EXPECT_EQ(out.items[i].feature, expected.items[i].feature);
    }
  }
}

}  // namespace
