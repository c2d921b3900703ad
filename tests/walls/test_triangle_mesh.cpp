// Tests of TriangleMesh (engine/walls/triangle_mesh.hpp): welding and validation, closest points
// on faces, edges and vertices, and the rule that gives one contact per local minimum (one face
// contact on a flat surface, wherever the centre is over it).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "engine/walls/plane_wall.hpp"
#include "engine/walls/triangle_mesh.hpp"
#include "walls/mesh_shapes.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::PlaneWall;
using dmls::engine::TriangleMesh;
using dmls::engine::Vec3;
using dmls::engine::WallTouch;
using dmls::engine::WallTouches;
using dmls::engine::test::touch_is;
using dmls::engine::test::touches_of;
namespace shapes = dmls::engine::test;

std::uint32_t vertex_at(const TriangleMesh& mesh, const Vec3& p) {
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.vertices()[v] == p) return mesh.vertex_feature(v);
  ADD_FAILURE() << "no vertex at " << p.x << ' ' << p.y << ' ' << p.z;
  return 0;
}

std::uint32_t edge_between(const TriangleMesh& mesh, const Vec3& p, const Vec3& q) {
  for (std::uint32_t e = 0; e < mesh.edge_count(); ++e) {
    const Vec3 a = mesh.vertices()[mesh.edge(e)[0]];
    const Vec3 b = mesh.vertices()[mesh.edge(e)[1]];
    if ((a == p && b == q) || (a == q && b == p)) return mesh.edge_feature(e);
  }
  ADD_FAILURE() << "no such edge";
  return 0;
}

/// A flat mesh must feel like a plane: one face touch with the plane's point, normal, distance.
void expect_like_plane(const TriangleMesh& mesh, const PlaneWall& plane, const Vec3& centre) {
  SCOPED_TRACE(::testing::Message() << "centre " << centre.x << ' ' << centre.y << ' ' << centre.z);
  const auto out = touches_of(mesh, centre, 0.5);
  const auto expected = touches_of(plane, centre, 0.5);
  ASSERT_EQ(expected.count, 1);
  ASSERT_EQ(out.count, 1);
  const WallTouch& e = expected.items[0];
  EXPECT_TRUE(touch_is(out.items[0], e.point, e.normal, e.distance, out.items[0].feature, 1e-15));
  EXPECT_LT(out.items[0].feature, mesh.triangle_count()) << "not a face touch";
}

TEST(WallMeshTopology, TwoTriangleSquare) {
  const TriangleMesh mesh(shapes::two_triangle_square(), "square");
  EXPECT_EQ(mesh.triangle_count(), 2u);
  EXPECT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.edge_count(), 5u);
  // Feature id ranges: faces, then edges, then vertices.
  EXPECT_EQ(mesh.edge_feature(0), 2u);
  EXPECT_EQ(mesh.vertex_feature(0), 7u);
}

TEST(WallMeshTopology, CornersWithinTheToleranceAreWelded) {
  auto corners = shapes::two_triangle_square();
  corners[3] += Vec3{1e-9, -1e-9, 0};
  corners[4] += Vec3{0, 1e-9, 1e-9};
  const TriangleMesh welded(corners, "welded");
  EXPECT_EQ(welded.vertex_count(), 4u);
  EXPECT_EQ(welded.edge_count(), 5u);
  corners[3] += Vec3{1e-3, 0, 0};
  const TriangleMesh apart(corners, "apart");
  EXPECT_EQ(apart.vertex_count(), 5u);
  EXPECT_EQ(apart.edge_count(), 6u);
}

TEST(WallMeshFlat, CentreOverTheSharedDiagonal) {
  const TriangleMesh mesh(shapes::two_triangle_square(), "square");
  const PlaneWall plane({0, 0, 0}, {0, 0, 1});
  for (const double s : {0.5, 0.25, 0.3, 0.7, 0.123456789})
    expect_like_plane(mesh, plane, {s, s, 0.3});
}

TEST(WallMeshFlat, CentreOverAVertex) {
  const TriangleMesh mesh(shapes::two_triangle_square(), "square");
  const PlaneWall plane({0, 0, 0}, {0, 0, 1});
  for (const Vec3 v : {Vec3{0, 0, 0}, Vec3{1, 1, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}})
    expect_like_plane(mesh, plane, v + Vec3{0, 0, 0.3});
}

TEST(WallMeshFlat, CentreOverTheHubOfAFan) {
  const Vec3 hub{0.5, 0.5, 0};
  const std::vector<Vec3> fan{{0, 0, 0}, {1, 0, 0}, hub, {1, 0, 0}, {1, 1, 0}, hub,
                              {1, 1, 0}, {0, 1, 0}, hub, {0, 1, 0}, {0, 0, 0}, hub};
  const TriangleMesh mesh(fan, "fan");
  const PlaneWall plane({0, 0, 0}, {0, 0, 1});
  expect_like_plane(mesh, plane, hub + Vec3{0, 0, 0.3});
  expect_like_plane(mesh, plane, {0.5, 0.2, 0.3});  // over a spoke
}

TEST(WallMeshFlat, RandomCentresOverTheSquareFeelThePlane) {
  const TriangleMesh mesh(shapes::two_triangle_square(), "square");
  const PlaneWall plane({0, 0, 0}, {0, 0, 1});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 200; ++i) expect_like_plane(mesh, plane, {u(rng), u(rng), 0.5 * u(rng)});
}

TEST(WallMeshFlat, TwoSidedWithMixedWinding) {
  auto corners = shapes::two_triangle_square();
  std::swap(corners[4], corners[5]);  // the second triangle now faces -z
  const TriangleMesh mesh(corners, "mixed");
  expect_like_plane(mesh, PlaneWall({0, 0, 0}, {0, 0, 1}), {0.3, 0.3, 0.3});
  expect_like_plane(mesh, PlaneWall({0, 0, 0}, {0, 0, -1}), {0.3, 0.3, -0.2});
}

TEST(WallMeshBoundary, OpenEdge) {
  const TriangleMesh mesh(shapes::two_triangle_square(), "square");
  const auto out = touches_of(mesh, {1.3, 0.5, 0.4}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1, 0.5, 0}, {0.6, 0, 0.8}, 0.5,
                       edge_between(mesh, {1, 0, 0}, {1, 1, 0})));
}

TEST(WallMeshBoundary, CornerOfOneTriangle) {
  const TriangleMesh mesh(shapes::two_triangle_square(), "square");
  const auto out = touches_of(mesh, {1.3, -0.4, 0}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1, 0, 0}, {0.6, -0.8, 0}, 0.5, vertex_at(mesh, {1, 0, 0})));
}

TEST(WallMeshBoundary, CornerSharedByBothTriangles) {
  const TriangleMesh mesh(shapes::two_triangle_square(), "square");
  const auto out = touches_of(mesh, {-0.3, -0.4, 0}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {0, 0, 0}, {-0.6, -0.8, 0}, 0.5, vertex_at(mesh, {0, 0, 0})));
}

TEST(WallMeshSolid, ConvexEdgeOfACube) {
  const TriangleMesh cube(shapes::unit_cube(), "cube");
  const auto out = touches_of(cube, {1.3, 0.5, 1.4}, 0.6);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(touch_is(out.items[0], {1, 0.5, 1}, {0.6, 0, 0.8}, 0.5,
                       edge_between(cube, {1, 0, 1}, {1, 1, 1})));
}

TEST(WallMeshSolid, ConvexCornerOfACube) {
  const TriangleMesh cube(shapes::unit_cube(), "cube");
  const auto out = touches_of(cube, {1.3, 1.3, 1.3}, 0.6);
  ASSERT_EQ(out.count, 1);
  const double s = 1 / std::sqrt(3.0);
  EXPECT_TRUE(touch_is(out.items[0], {1, 1, 1}, {s, s, s}, 0.3 * std::sqrt(3.0),
                       vertex_at(cube, {1, 1, 1}), 1e-15));
}

TEST(WallMeshSolid, FaceOfACubeOverItsDiagonal) {
  const TriangleMesh cube(shapes::unit_cube(), "cube");
  expect_like_plane(cube, PlaneWall({0, 0, 1}, {0, 0, 1}), {0.4, 0.4, 1.3});
  expect_like_plane(cube, PlaneWall({0, 0, 1}, {0, 0, 1}), {0.4, 0.6, 1.3});
}

TEST(WallMeshSolid, InsideAConcaveCornerTouchesThreeFaces) {
  const TriangleMesh cube(shapes::unit_cube(), "cube");
  const auto out = touches_of(cube, {0.1, 0.2, 0.3}, 0.5);
  ASSERT_EQ(out.count, 3);
  std::set<std::pair<double, double>> pushes;  // (distance, normal . (1, 2, 3))
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(out.items[i].feature, cube.triangle_count());
    pushes.insert(
        {std::round(out.items[i].distance * 10) / 10, dot(out.items[i].normal, {1, 2, 3})});
  }
  EXPECT_EQ(pushes, (std::set<std::pair<double, double>>{{0.1, 1}, {0.2, 2}, {0.3, 3}}));
}

TEST(WallMeshCapacity, MoreTouchesThanFitAreReported) {
  const TriangleMesh prism(shapes::open_prism(12), "prism");
  const double inradius = std::cos(std::numbers::pi / 12);
  WallTouches out;
  EXPECT_FALSE(prism.touch({0, 0, 0.5}, inradius + 0.01, out));
  EXPECT_EQ(out.count, WallTouches::kCapacity);
  EXPECT_TRUE(prism.touch({0, 0, 0.5}, inradius - 0.01, out));
  EXPECT_EQ(out.count, 0);
}

void expect_rejected(const std::vector<Vec3>& corners, const std::string& needle) {
  try {
    const TriangleMesh mesh(corners, "part.stl");
    ADD_FAILURE() << "accepted a mesh that should fail with: " << needle;
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("part.stl"), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

TEST(WallMeshValidation, BadMeshesAreRejectedWithTheName) {
  expect_rejected({}, "no triangles");
  expect_rejected({{0, 0, 0}, {1, 0, 0}}, "whole triangles");
  expect_rejected({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, "degenerate");
  expect_rejected({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}, "degenerate");
  expect_rejected({{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}}, "not finite");
  // Three triangles on the edge (0,0,0)-(1,0,0).
  expect_rejected({{0, 0, 0},
                   {1, 0, 0},
                   {0, 1, 0},
                   {0, 0, 0},
                   {1, 0, 0},
                   {0, -1, 0},
                   {0, 0, 0},
                   {1, 0, 0},
                   {0, 0, 1}},
                  "non-manifold");
}

}  // namespace
