// Mesh walls in the process: a recoater blade of any profile, and fixtures standing in the bed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/process/process_run.hpp"
#include "support/engine_inputs.hpp"

namespace dmls::engine {
namespace {

constexpr double kDiameter = 30e-6;
constexpr double kLayer = 0.06e-3;

/// Deposit and recoat a small bed of 30 um powder (softened contacts, as the reference bed's).
ProcessSpec small_bed() {
  ProcessSpec spec = dmls::testing::process_spec();
  spec.materials[0].mechanics_youngs_modulus = 5e6;
  spec.bed.length = 0.45e-3;
  spec.bed.width = 0.3e-3;
  spec.bed.layer_thickness = kLayer;
  spec.bed.wall_height = 0.2e-3;
  spec.stages = {DepositSpec{.settle_speed = 5e-3, .max_duration = 0.02}, dmls::testing::recoat()};
  return spec;
}

/// The prism over a convex polygon in the x-z plane (counter-clockwise seen from +y), from
/// y = y0 to y = y1, closed by its two end caps.
TriangleMesh prism(const std::vector<Vec3>& section, double y0, double y1) {
  std::vector<Vec3> corners;
  const Vec3 near{0, y0, 0};
  const Vec3 far{0, y1, 0};
  const std::size_t n = section.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& a = section[k];
    const Vec3& b = section[(k + 1) % n];
    corners.insert(corners.end(), {a + near, b + near, b + far, a + near, b + far, a + far});
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    corners.insert(corners.end(), {section[0] + near, section[k + 1] + near, section[k] + near,
                                   section[0] + far, section[k] + far, section[k + 1] + far});
  }
  return TriangleMesh(corners, "prism");
}

/// The straight blade as a mesh: the box the recoat uses (x from -2 d to 0, z from the lower edge
/// up a metre, across three widths), in the blade's frame.
TriangleMesh straight_blade_mesh(const BedSpec& bed) {
  return prism({{-2 * kDiameter, 0, 0}, {0, 0, 0}, {0, 0, 1.0}, {-2 * kDiameter, 0, 1.0}},
               -bed.width, 2 * bed.width);
}

/// A blade whose lower edge is a half cylinder of `radius` (a rubber or rounded steel blade):
/// its lowest line at x = -radius, z = 0; its front face at x = 0 above z = radius.
TriangleMesh rounded_blade_mesh(const BedSpec& bed, double radius, int segments) {
  std::vector<Vec3> section;
  for (int k = 0; k <= segments; ++k) {  // from the back (angle pi) under to the front (2 pi)
    const double angle = std::numbers::pi * (1.0 + static_cast<double>(k) / segments);
    section.push_back({-radius + radius * std::cos(angle), 0, radius + radius * std::sin(angle)});
  }
  section.push_back({0, 0, 10 * radius});
  section.push_back({-2 * radius, 0, 10 * radius});
  return prism(section, -0.1 * bed.width, 1.1 * bed.width);
}

/// Every centre at most the soft contact's overlap above the layer (what the blade guarantees).
void expect_swept_to_the_layer(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(p.position[i].z, kLayer + 0.05 * 0.5 * kDiameter)
        << "particle " << p.id[i] << " at x = " << p.position[i].x << " lies above the layer";
  }
}

TEST(MeshWalls, TheStraightBladeAsAMeshLeavesTheLayerTheBoxLeaves) {
  ProcessObserver quiet;
  ProcessRun box(small_bed(), quiet);
  box.run_all();
  ProcessSpec spec = small_bed();
  spec.mesh_walls = {{straight_blade_mesh(spec.bed), WallMotion::blade}};
  ProcessRun mesh(spec, quiet);
  mesh.run_all();
  expect_swept_to_the_layer(mesh.particles());
  // The same surfaces: touches differ only by rounding, which the sweep's chaos amplifies, so the
  // two beds agree in count to a few particles, not bit for bit.
  const double kept_by_box = static_cast<double>(box.particles().size());
  ASSERT_GT(kept_by_box, 150.0);
  EXPECT_NEAR(static_cast<double>(mesh.particles().size()), kept_by_box, 0.03 * kept_by_box);
}

TEST(MeshWalls, ARoundedBladeSweepsTheLayerToItsLowerEdge) {
  ProcessSpec spec = small_bed();
  spec.mesh_walls = {{rounded_blade_mesh(spec.bed, 0.1e-3, 16), WallMotion::blade}};
  ProcessObserver quiet;
  ProcessRun run(spec, quiet);
  run.run_all();
  const Particles& p = run.particles();
  EXPECT_GT(p.size(), 150u) << "the blade left no layer";
  // Unlike the straight blade, the curve presses the powder down as it passes over it, and the
  // softened bed springs back a little after it: a particle may end a few per cent of a radius
  // above the edge's line (one did, by 12 % of its radius), never a radius.
  std::vector<double> tops;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(p.position[i].z, kLayer + 0.25 * 0.5 * kDiameter)
        << "particle " << p.id[i] << " at x = " << p.position[i].x << " lies above the layer";
    tops.push_back(p.position[i].z + p.radius[i]);
  }
  std::sort(tops.begin(), tops.end());
  EXPECT_LT(tops[tops.size() * 99 / 100], kLayer + 0.5 * 0.5 * kDiameter);
}

TEST(MeshWalls, AFixedBaffleKeepsThePowderOnItsSides) {
  // A vertical sheet across the bed at mid-length: the pour heaps on both sides; none crosses it.
  ProcessSpec spec = small_bed();
  spec.stages = {DepositSpec{.settle_speed = 5e-3, .max_duration = 0.02}};
  const double middle = 0.5 * spec.bed.length;
  const double w = spec.bed.width;
  spec.mesh_walls = {{TriangleMesh({{middle, -w, 0},
                                    {middle, 2 * w, 0},
                                    {middle, 2 * w, 1.0},
                                    {middle, -w, 0},
                                    {middle, 2 * w, 1.0},
                                    {middle, -w, 1.0}},
                                   "baffle"),
                      WallMotion::fixed}};
  ProcessObserver quiet;
  ProcessRun run(spec, quiet);
  run.run_all();
  const Particles& p = run.particles();
  ASSERT_GT(p.size(), 100u);
  int before = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(std::abs(p.position[i].x - middle), 0.95 * p.radius[i])
        << "particle " << p.id[i] << " sits in the baffle";
    before += p.position[i].x < middle ? 1 : 0;
  }
  EXPECT_GT(before, 0);
  EXPECT_LT(before, static_cast<int>(p.size()));
}

/// The message of the refusal of `spec`, or "" when it is accepted.
std::string refusal(const ProcessSpec& spec) {
  try {
    check_process_spec(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MeshWalls, ABladeMustStartAtTheNearEndAtTheLayersTopAcrossTheBed) {
  ProcessSpec spec = small_bed();
  const TriangleMesh blade = straight_blade_mesh(spec.bed);
  spec.mesh_walls = {{blade, WallMotion::blade}};
  EXPECT_EQ(refusal(spec), "");
  spec.mesh_walls = {{blade.translated({10e-6, 0, 0}), WallMotion::blade}};
  EXPECT_NE(refusal(spec).find("its front is at x = 1e-05 m in the blade's frame"),
            std::string::npos)
      << refusal(spec);
  spec.mesh_walls = {{blade.translated({0, 0, -5e-6}), WallMotion::blade}};
  EXPECT_NE(refusal(spec).find("its lowest point is at z = -5e-06 m"), std::string::npos)
      << refusal(spec);
  spec.mesh_walls = {
      {prism({{-60e-6, 0, 0}, {0, 0, 0}, {0, 0, 1e-3}}, 0.0, 0.2e-3), WallMotion::blade}};
  EXPECT_NE(refusal(spec).find("it spans y = 0 to 0.0002 m; it must span the bed's width"),
            std::string::npos)
      << refusal(spec);
  spec.mesh_walls = {{blade, WallMotion::blade}, {blade, WallMotion::blade}};
  EXPECT_NE(refusal(spec).find("2 walls are the recoater's blade"), std::string::npos);
  spec.mesh_walls = {{blade, WallMotion::blade}};
  spec.stages = {DepositSpec{.settle_speed = 1e-3, .max_duration = 0.05}};
  EXPECT_EQ(refusal(spec), "a blade wall is given but no stage recoats");
}

}  // namespace
}  // namespace dmls::engine
