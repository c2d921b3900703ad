// Tests of the Rosenthal imposed field (engine/laser/rosenthal.hpp) against values of the closed
// form worked out by hand, and of which particles it reaches.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/laser/rosenthal.hpp"

namespace dmls::engine {
namespace {

// v / (2 alpha) = 1e4 1/m, so the exponent is -(xi + R) / 0.1 mm; eta P / (2 pi k) = 0.7958 K m.
RosenthalSource source() {
  return {.absorbed_power = 100.0,
          .conductivity = 20.0,
          .diffusivity = 5e-6,
          .speed = 0.1,
          .ambient = 300.0,
          .max_temperature = 1e5,
          .spot_radius = 1e-3,
          .depth = 1e-3,
          .min_distance = 1e-5};
}

Particles spheres_at(const std::vector<Vec3>& centres) {
  Particles p;
  for (const Vec3& c : centres) {
    ParticleState s;
    s.position = c;
    s.radius = 1e-5;
    s.density = 7800.0;
    p.add(s);
  }
  return p;
}

/// Depths below a flat surface at height `top`; particles above it are at depth 0.
std::vector<double> depths(const Particles& p, double top) {
  std::vector<double> d;
  for (const Vec3& c : p.position) d.push_back(std::max(top - c.z, 0.0));
  return d;
}

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(Rosenthal, TemperatureIsTheClosedFormAtSamplePoints) {
  const RosenthalSource s = source();
  // At R = 0.1 mm the prefactor is 100 / (2 pi 20 1e-4) = 7957.747 K.
  EXPECT_LT(relative(s.temperature(0.0, 1e-4), 300.0 + 7957.747154594767 * std::exp(-1.0)), 1e-12);
  EXPECT_LT(relative(s.temperature(0.0, 1e-4), 3227.4915762), 1e-10);
  EXPECT_LT(relative(s.temperature(-1e-4, 1e-4), 8257.7471546), 1e-10);  // right behind: e^0
  EXPECT_LT(relative(s.temperature(1e-4, 1e-4), 1376.9639651), 1e-10);   // ahead: e^-2
  // R = 0.5 mm, xi = -0.3 mm: 1591.549 K e^-2 + 300 K.
  EXPECT_LT(relative(s.temperature(-3e-4, 5e-4), 515.3927930), 1e-9);
}

TEST(Rosenthal, DistanceIsFlooredAndTemperatureCapped) {
  RosenthalSource s = source();
  // Floored at 10 um: 100 / (2 pi 20 1e-5) e^-0.1 + 300 = 72304.674 K.
  EXPECT_LT(relative(s.temperature(0.0, 1e-5), 72304.673887), 1e-10);
  EXPECT_EQ(s.temperature(0.0, 1e-6), s.temperature(0.0, 1e-5));
  EXPECT_EQ(s.temperature(0.0, 0.0), s.temperature(0.0, 1e-5));
  s.max_temperature = 2000.0;
  EXPECT_EQ(s.temperature(-1e-4, 1e-4), 2000.0);
  EXPECT_LT(relative(s.temperature(1e-4, 1e-4), 1376.9639651), 1e-10);  // below the cap: as is
}

TEST(Rosenthal, TargetsUseTheBeamFrameAndDepthBelowTheSurface) {
  const RosenthalSource s = source();
  const double bx = 1e-3, by = 2e-3, top = 5e-4;
  const Particles p = spheres_at({
      {bx, by + 1e-4, top},         // 0.1 mm ahead (the beam moves along +y)
      {bx, by - 1e-4, top},         // 0.1 mm behind
      {bx + 4e-4, by - 3e-4, top},  // 0.4 mm aside, 0.3 mm behind: R = 0.5 mm
      {bx, by, top - 1e-4},         // 0.1 mm below the beam point
      {bx, by, top + 2e-4},         // above the nominal surface: depth 0, R floored
      {bx + 1.1e-3, by, top},       // outside the spot
      {bx, by, top - 1.1e-3},       // deeper than the field reaches
  });
  std::vector<double> t{1.0, 2.0};  // replaced, not appended to
  rosenthal_targets(p, s, {bx, by, 0.0, 1.0, true}, depths(p, top), t);
  ASSERT_EQ(t.size(), p.size());
  EXPECT_LT(relative(t[0], 1376.9639651), 1e-9);
  EXPECT_LT(relative(t[1], 8257.7471546), 1e-9);
  EXPECT_LT(relative(t[2], 515.3927930), 1e-9);
  EXPECT_LT(relative(t[3], 3227.4915762), 1e-9);
  EXPECT_LT(relative(t[4], 72304.673887), 1e-9);
  EXPECT_TRUE(std::isnan(t[5]));
  EXPECT_TRUE(std::isnan(t[6]));
}

TEST(Rosenthal, BeamOffImposesNothing) {
  const Particles p = spheres_at({{0.0, 0.0, 0.0}, {1e-5, 0.0, 0.0}});
  std::vector<double> t;
  rosenthal_targets(p, source(), {0.0, 0.0, 1.0, 0.0, false}, depths(p, 0.0), t);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(std::isnan(t[0]) && std::isnan(t[1]));
}

TEST(Rosenthal, AheadIsCoolerThanBehindAndAsideIsSymmetric) {
  const double dx = 0.6, dy = 0.8;  // beam direction
  std::vector<Vec3> centres;
  for (const double d : {2e-5, 5e-5, 1e-4, 3e-4, 6e-4}) {
    centres.push_back({d * dx, d * dy, 0.0});    // ahead
    centres.push_back({-d * dx, -d * dy, 0.0});  // behind
    centres.push_back({-d * dy, d * dx, 0.0});   // left
    centres.push_back({d * dy, -d * dx, 0.0});   // right
  }
  const Particles p = spheres_at(centres);
  std::vector<double> t;
  rosenthal_targets(p, source(), {0.0, 0.0, dx, dy, true}, depths(p, 0.0), t);
  for (std::size_t i = 0; i < t.size(); i += 4) {
    EXPECT_LT(t[i], t[i + 1]) << i;
    EXPECT_LT(t[i], t[i + 2]) << i;  // aside lies between ahead and behind
    EXPECT_LT(t[i + 2], t[i + 1]) << i;
    EXPECT_LT(relative(t[i + 2], t[i + 3]), 1e-12) << i;
  }
}

TEST(Rosenthal, ManyParticlesMatchTheFormulaOneByOne) {
  // Enough particles for the threaded loop.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.2e-3, 1.2e-3);
  std::vector<Vec3> centres(10000);
  for (Vec3& c : centres) c = {u(rng), u(rng), 0.5 * u(rng)};
  const Particles p = spheres_at(centres);
  RosenthalSource s = source();
  s.depth = 5e-4;
  const double top = 2e-4;
  std::vector<double> t;
  rosenthal_targets(p, s, {1e-4, -2e-4, 1.0, 0.0, true}, depths(p, top), t);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const double x = centres[i].x - 1e-4, y = centres[i].y + 2e-4;
    const double depth = std::max(top - centres[i].z, 0.0);
    if (x * x + y * y > 1e-6 || depth > 5e-4) {
      EXPECT_TRUE(std::isnan(t[i])) << i;
      continue;
    }
    ++inside;
    const double r = std::max(std::sqrt(x * x + y * y + depth * depth), 1e-5);
    const double expected =
        300.0 + 100.0 / (2.0 * std::numbers::pi * 20.0 * r) * std::exp(-1e4 * (x + r));
    EXPECT_LT(relative(t[i], std::min(expected, 1e5)), 1e-13) << i;
  }
  // The spot holds pi (1 mm)^2 / (2.4 mm)^2 = 55 % of the square, 3/4 of that shallow enough.
  EXPECT_GT(inside, 3500u);
}

}  // namespace
}  // namespace dmls::engine
