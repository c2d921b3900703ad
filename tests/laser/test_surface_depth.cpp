#include <gtest/gtest.h>

#include "engine/laser/surface_depth.hpp"

namespace dmls::engine {
namespace {

void add(Particles& p, double x, double y, double z, double r = 1e-5) {
  ParticleState s;
  s.position = {x, y, z};
  s.radius = r;
  s.density = 7800.0;
  p.add(s);
}

TEST(SurfaceDepth, TwoLayersOfATiltedBedMeasureFromTheirLocalTop) {
  Particles p;
  // Two layers of spheres on a surface that rises by 0.1 mm over 1 mm along x.
  for (int k = 0; k < 50; ++k) {
    const double x = k * 2e-5;
    const double base = 0.1 * x;
    add(p, x, 0.0, base + 1e-5);  // bottom layer
    add(p, x, 0.0, base + 3e-5);  // top layer
  }
  const std::vector<double> depth = depth_below_surface(p, 2e-5);
  for (int k = 2; k < 48; ++k) {
    // The top sphere's centre is a radius below the local top (its own, up to the slope over a
    // neighbourhood of up to two columns); the bottom one is a diameter further down.
    EXPECT_NEAR(depth[2 * k + 1], 1e-5, 4.1e-6) << k;
    EXPECT_NEAR(depth[2 * k], 3e-5, 4.1e-6) << k;
  }
}

TEST(SurfaceDepth, AStrayParticleOnTopHidesOnlyItsNeighbourhood) {
  Particles p;
  for (int k = 0; k < 20; ++k) add(p, k * 2e-5, 0.0, 1e-5);
  add(p, 0.0, 0.0, 5e-5);  // resting high above the left end
  const std::vector<double> depth = depth_below_surface(p, 2e-5);
  EXPECT_NEAR(depth[0], 5e-5, 1e-12);
  EXPECT_NEAR(depth[10], 1e-5, 1e-12);
  EXPECT_THROW(depth_below_surface(p, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace dmls::engine
