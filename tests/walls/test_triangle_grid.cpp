// Property tests of the mesh search grid (engine/walls/triangle_grid.hpp, via TriangleMesh): for
// random queries it must find exactly the triangles a scan over all of them finds, each once, and
// the mesh's touches must agree with a brute-force point-triangle distance written here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "engine/walls/triangle_mesh.hpp"
#include "walls/touch_expectations.hpp"

namespace {

using dmls::engine::TriangleMesh;
using dmls::engine::Vec3;
using dmls::engine::WallTouches;
using dmls::engine::walls_detail::Aabb;

/// Random, well-shaped triangles scattered through [0, 10]^3, a few of them large.
std::vector<Vec3> random_soup(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> position(0, 10);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Vec3> corners;
  while (static_cast<int>(corners.size()) < 3 * count) {
    const double size = corners.size() % 60 == 0 ? 4.0 : 0.8;
    const Vec3 a{position(rng), position(rng), position(rng)};
    const Vec3 b = a + size * Vec3{unit(rng), unit(rng), unit(rng)};
    const Vec3 c = a + size * Vec3{unit(rng), unit(rng), unit(rng)};
    if (norm(cross(b - a, c - a)) < 0.05 * size * size) continue;
    corners.insert(corners.end(), {a, b, c});
  }
  return corners;
}

Vec3 corner(const TriangleMesh& mesh, std::size_t t, int k) {
  return mesh.vertices()[mesh.triangle(t)[k]];
}

std::set<std::uint32_t> brute_force_near(const TriangleMesh& mesh, const Aabb& query) {
  std::set<std::uint32_t> ids;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3 a = corner(mesh, t, 0), b = corner(mesh, t, 1), c = corner(mesh, t, 2);
    const Aabb box{
        {std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})},
        {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})}};
    if (dmls::engine::walls_detail::overlaps(box, query)) ids.insert(t);
  }
  return ids;
}

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp(dot(p - a, b - a) / norm2(b - a), 0.0, 1.0);
  return norm(p - (a + t * (b - a)));
}

/// Distance from p to triangle abc: to the plane when p projects inside, else to the nearest side.
double triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const bool inside = dot(cross(b - a, p - a), n) >= 0 && dot(cross(c - b, p - b), n) >= 0 &&
                      dot(cross(a - c, p - c), n) >= 0;
  if (inside) return std::abs(dot(p - a, n)) / norm(n);
  return std::min(
      {segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

double mesh_distance(const TriangleMesh& mesh, const Vec3& p) {
  double best = INFINITY;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    best = std::min(
        best, triangle_distance(p, corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2)));
  return best;
}

TEST(WallMeshGrid, QueriesFindExactlyTheTrianglesAScanFinds) {
  std::mt19937_64 rng(2024);
  const TriangleMesh mesh(random_soup(rng, 400), "soup");
  std::uniform_real_distribution<double> position(-1, 11);
  std::uniform_real_distribution<double> half(0, 1.5);
  std::size_t found = 0;
  for (int q = 0; q < 1000; ++q) {
    const Vec3 centre{position(rng), position(rng), position(rng)};
    const double h = q % 10 == 0 ? 0.0 : half(rng);
    const Aabb query{centre - Vec3{h, h, h}, centre + Vec3{h, h, h}};
    std::map<std::uint32_t, int> visits;
    mesh.for_each_triangle_near(query, [&](std::uint32_t t) { ++visits[t]; });
    std::set<std::uint32_t> ids;
    for (const auto& [t, n] : visits) {
      EXPECT_EQ(n, 1) << "triangle " << t << " reported " << n << " times";
      ids.insert(t);
    }
    ASSERT_EQ(ids, brute_force_near(mesh, query)) << "query " << q;
    found += ids.size();
  }
  EXPECT_GT(found, 1000u);  // the queries did find triangles, so the comparison means something
}

TEST(WallMeshGrid, TouchesAgreeWithBruteForceDistances) {
  std::mt19937_64 rng(99);
  const TriangleMesh mesh(random_soup(rng, 200), "soup");
  std::uniform_real_distribution<double> position(-0.5, 10.5);
  std::uniform_real_distribution<double> reach_of(0.05, 1.0);
  int touching = 0;
  for (int q = 0; q < 1000; ++q) {
    const Vec3 centre{position(rng), position(rng), position(rng)};
    const double reach = reach_of(rng);
    WallTouches out;
    ASSERT_TRUE(mesh.touch(centre, reach, out));
    const double nearest = mesh_distance(mesh, centre);
    if (nearest >= reach) {
      EXPECT_EQ(out.count, 0) << "query " << q;
      continue;
    }
    ++touching;
    ASSERT_GE(out.count, 1) << "query " << q << " missed a triangle at " << nearest;
    double closest = INFINITY;
    for (int i = 0; i < out.count; ++i) {
      const auto& t = out.items[i];
      closest = std::min(closest, t.distance);
      EXPECT_NEAR(t.distance, norm(centre - t.point), 1e-12);
      EXPECT_NEAR(mesh_distance(mesh, t.point), 0.0, 1e-12) << "touch point off the mesh";
      EXPECT_TRUE(dmls::engine::test::near(t.point + t.distance * t.normal, centre, 1e-12));
    }
    EXPECT_NEAR(closest, nearest, 1e-12) << "query " << q;
  }
  EXPECT_GT(touching, 100);
}

}  // namespace
