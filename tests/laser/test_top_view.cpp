// Tests of TopView (engine/laser/top_view.hpp): visible areas against disc and lens areas, and
// pixel ownership against a brute-force ray cast over all particles.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/laser/top_view.hpp"
#include "laser/beds.hpp"

namespace dmls::engine {
namespace {

using laser_test::add_sphere;

constexpr double kPi = std::numbers::pi;
constexpr double kR = 20e-6;

double disc_area(double r) {
  return kPi * r * r;
}

// The overlap of two discs of radius r whose centres are d apart.
double lens_area(double r, double d) {
  return 2.0 * r * r * std::acos(d / (2.0 * r)) - 0.5 * d * std::sqrt(4.0 * r * r - d * d);
}

TEST(TopView, RasterCoversTheRectangleAndNothingLiesOutside) {
  Particles p;
  add_sphere(p, {0.3e-3, 0.3e-3, 0.0}, 1e-3);  // covers the whole raster and beyond
  const TopView six(p, 0.0, 0.6e-3, 0.0, 0.3e-3, 1e-4);
  EXPECT_EQ(six.columns(), 6);
  EXPECT_EQ(six.rows(), 3);
  EXPECT_EQ(TopView(p, 0.0, 0.65e-3, 0.0, 0.3e-3, 1e-4).columns(), 7);
  EXPECT_EQ(six.owner(0, 0), 0);
  EXPECT_EQ(six.owner(5, 2), 0);
  EXPECT_EQ(six.owner(-1, 0), -1);
  EXPECT_EQ(six.owner(6, 0), -1);
  EXPECT_EQ(six.owner(0, 3), -1);
  EXPECT_DOUBLE_EQ(six.centre_x(2), 2.5e-4);
  EXPECT_DOUBLE_EQ(six.centre_y(-1), -0.5e-4);
}

TEST(TopView, SingleSphereVisibleAreaConvergesToItsDisc) {
  Particles p;
  add_sphere(p, {1.3e-6, -0.7e-6, 5e-6}, kR);  // off the pixel lattice's symmetry
  std::vector<double> error;
  for (const double per_radius : {4.0, 16.0, 64.0}) {
    const TopView view(p, -30e-6, 30e-6, -30e-6, 30e-6, kR / per_radius);
    error.push_back(std::abs(view.visible_area(1)[0] / disc_area(kR) - 1.0));
  }
  EXPECT_LT(error[0], 0.05);
  EXPECT_LT(error[1], 0.01);
  EXPECT_LT(error[2], 0.002);
  EXPECT_LT(error[2], error[0]);
}

TEST(TopView, SphereBelowAnotherIsInvisible) {
  Particles p;
  add_sphere(p, {0.0, 0.0, 0.0}, kR);            // same disc, lower
  add_sphere(p, {0.0, 0.0, 10e-6}, kR);          // on top
  add_sphere(p, {2e-6, 1e-6, -5e-6}, 0.5 * kR);  // smaller, inside the others' shadow
  const TopView view(p, -30e-6, 30e-6, -30e-6, 30e-6, kR / 16);
  const std::vector<double> area = view.visible_area(3);
  EXPECT_EQ(area[0], 0.0);
  EXPECT_EQ(area[2], 0.0);
  EXPECT_NEAR(area[1], disc_area(kR), 0.01 * disc_area(kR));
}

TEST(TopView, OverlapInProjectionGoesToTheHigherSphere) {
  // Centres one radius apart; the upper sphere's centre is a radius higher, so its surface is the
  // higher one everywhere over the overlap. Tried with the upper sphere first and second.
  for (const bool upper_first : {true, false}) {
    Particles p;
    const Vec3 lower{0.0, 0.0, 0.0};
    const Vec3 upper{kR, 0.0, 1.01 * kR};
    add_sphere(p, upper_first ? upper : lower, kR);
    add_sphere(p, upper_first ? lower : upper, kR);
    const TopView view(p, -30e-6, 50e-6, -30e-6, 30e-6, kR / 64);
    const std::vector<double> area = view.visible_area(2);
    const double a_upper = area[upper_first ? 0 : 1];
    const double a_lower = area[upper_first ? 1 : 0];
    EXPECT_NEAR(a_upper, disc_area(kR), 0.002 * disc_area(kR));
    const double shadowed = disc_area(kR) - lens_area(kR, kR);  // 1.913 r^2
    EXPECT_NEAR(a_lower, shadowed, 0.004 * shadowed);
  }
}

TEST(TopView, TiesGoToTheLowerIndex) {
  Particles p;
  add_sphere(p, {0.0, 0.0, 0.0}, kR);
  add_sphere(p, {0.0, 0.0, 0.0}, kR);
  const TopView view(p, -30e-6, 30e-6, -30e-6, 30e-6, kR / 8);
  const std::vector<double> area = view.visible_area(2);
  EXPECT_GT(area[0], 0.0);
  EXPECT_EQ(area[1], 0.0);
}

TEST(TopView, OwnersMatchABruteForceRayCast) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> xy(0.0, 200e-6);
  std::uniform_real_distribution<double> z(0.0, 40e-6);
  std::uniform_real_distribution<double> r(8e-6, 20e-6);
  Particles p;
  for (int i = 0; i < 300; ++i) add_sphere(p, {xy(rng), xy(rng), z(rng)}, r(rng));
  const TopView view(p, 10e-6, 190e-6, 5e-6, 180e-6, 2.5e-6);
  std::int64_t covered = 0;
  for (std::int64_t row = 0; row < view.rows(); ++row) {
    for (std::int64_t col = 0; col < view.columns(); ++col) {
      const double x = 10e-6 + (static_cast<double>(col) + 0.5) * 2.5e-6;
      const double y = 5e-6 + (static_cast<double>(row) + 0.5) * 2.5e-6;
      std::int64_t best = -1;
      double best_top = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double dx = x - p.position[i].x, dy = y - p.position[i].y;
        const double r2 = p.radius[i] * p.radius[i];
        if (dx * dx + dy * dy > r2) continue;
        const double top = p.position[i].z + std::sqrt(r2 - dx * dx - dy * dy);
        if (top > best_top) {
          best_top = top;
          best = static_cast<std::int64_t>(i);
        }
      }
      ASSERT_EQ(view.owner(col, row), best) << col << ", " << row;
      covered += best >= 0;
    }
  }
  EXPECT_GT(covered, view.columns() * view.rows() / 2);  // the check saw a crowded bed
}

TEST(TopView, InvalidGeometryThrows) {
  Particles p;
  add_sphere(p, {0.0, 0.0, 0.0}, kR);
  const double nan = std::nan("");
  EXPECT_THROW(TopView(p, 0.0, 1e-4, 0.0, 1e-4, 0.0), std::invalid_argument);
  EXPECT_THROW(TopView(p, 0.0, 1e-4, 0.0, 1e-4, -1e-6), std::invalid_argument);
  EXPECT_THROW(TopView(p, 0.0, 1e-4, 0.0, 1e-4, nan), std::invalid_argument);
  EXPECT_THROW(TopView(p, 1e-4, 1e-4, 0.0, 1e-4, 1e-6), std::invalid_argument);
  EXPECT_THROW(TopView(p, 0.0, 1e-4, 2e-4, 1e-4, 1e-6), std::invalid_argument);
  EXPECT_THROW(TopView(p, 0.0, 1.0, 0.0, 1.0, 1e-6), std::invalid_argument);  // 10^12 pixels
  add_sphere(p, {nan, 0.0, 0.0}, kR);
  EXPECT_THROW(TopView(p, 0.0, 1e-4, 0.0, 1e-4, 1e-6), std::invalid_argument);
}

TEST(TopView, VisibleAreaNeedsEveryOwner) {
  Particles p;
  add_sphere(p, {0.0, 0.0, 0.0}, kR);
  add_sphere(p, {40e-6, 0.0, 0.0}, kR);
  const TopView view(p, -30e-6, 70e-6, -30e-6, 30e-6, kR / 4);
  EXPECT_THROW(view.visible_area(1), std::out_of_range);
  EXPECT_EQ(view.visible_area(5).size(), 5u);
}

}  // namespace
}  // namespace dmls::engine
