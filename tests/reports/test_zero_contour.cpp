// Tests of the zero line of a gridded field (reports/zero_contour.hpp), the boundary the
// surrogate maps draw around the region the constraints allow: fields whose zero lines are known.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "reports/zero_contour.hpp"

namespace {

using dmls::reports::Segment;
using dmls::reports::zero_contour;

std::vector<double> steps(int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(static_cast<double>(i) / (n - 1));
  return v;
}

std::vector<double> sampled(const std::vector<double>& x, const std::vector<double>& y,
                            double (*f)(double, double)) {
  std::vector<double> values;
  for (const double xi : x) {
    for (const double yj : y) values.push_back(f(xi, yj));
  }
  return values;
}

// A linear field is interpolated exactly: every segment lies on its zero line, and the segments
// join into the whole line across the grid.
TEST(ZeroContour, LiesOnTheZeroLineOfALinearField) {
  const auto x = steps(11), y = steps(7);
  const auto f = [](double a, double b) { return 0.3 + b - 0.5 * a - 0.2; };
  const std::vector<Segment> segments = zero_contour(x, y, sampled(x, y, f));
  ASSERT_FALSE(segments.empty());
  double length = 0.0;
  for (const Segment& s : segments) {
    EXPECT_NEAR(f(s[0], s[1]), 0.0, 1e-12);
    EXPECT_NEAR(f(s[2], s[3]), 0.0, 1e-12);
    length += std::hypot(s[2] - s[0], s[3] - s[1]);
  }
  // y = 0.5 x - 0.1 from x = 0.2 (y = 0) to x = 1 (y = 0.4).
  EXPECT_NEAR(length, std::hypot(0.8, 0.4), 1e-12);
}

// The unit circle: every crossing is within the interpolation error of the circle.
TEST(ZeroContour, TracesACircleWithinTheGridsInterpolationError) {
  std::vector<double> x, y;
  for (int i = 0; i <= 40; ++i) x.push_back(-2.0 + 0.1 * i);
  y = x;
  const auto f = [](double a, double b) { return 1.0 - (a * a + b * b); };
  const std::vector<Segment> segments = zero_contour(x, y, sampled(x, y, f));
  EXPECT_GE(segments.size(), 60u);
  for (const Segment& s : segments) {
    EXPECT_NEAR(std::hypot(s[0], s[1]), 1.0, 0.01);
    EXPECT_NEAR(std::hypot(s[2], s[3]), 1.0, 0.01);
  }
}

// A field that never crosses zero has no line; a field that does not fill the grid is refused.
TEST(ZeroContour, IsEmptyWithoutACrossingAndRefusesAShortField) {
  const auto x = steps(4), y = steps(3);
  EXPECT_TRUE(zero_contour(x, y, std::vector<double>(12, 1.0)).empty());
  EXPECT_TRUE(zero_contour(x, y, std::vector<double>(12, -1.0)).empty());
  EXPECT_THROW(zero_contour(x, y, std::vector<double>(11, 1.0)), std::invalid_argument);
}

// A saddle cell (corners +, -, +, -) gives two segments that keep the centre on its mean's side:
// with a positive centre the two negative corners are cut off.
TEST(ZeroContour, SplitsASaddleCellAroundTheCornersOfTheOtherSign) {
  const std::vector<double> x{0.0, 1.0}, y{0.0, 1.0};
  // values[i * 2 + j]: (0,0) = 1, (0,1) = -1, (1,0) = -1, (1,1) = 2; centre mean 0.25 > 0.
  const std::vector<Segment> segments = zero_contour(x, y, {1.0, -1.0, -1.0, 2.0});
  ASSERT_EQ(segments.size(), 2u);
  for (const Segment& s : segments) {
    // Each segment cuts off one negative corner: (1, 0) or (0, 1).
    const double mx = 0.5 * (s[0] + s[2]), my = 0.5 * (s[1] + s[3]);
    EXPECT_TRUE((mx > 0.5 && my < 0.5) || (mx < 0.5 && my > 0.5)) << mx << ", " << my;
  }
}

}  // namespace
