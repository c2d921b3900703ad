#include "zero_contour.hpp"

#include <stdexcept>

namespace dmls::reports {

namespace {

struct Corner {
  double x, y, value;
};

bool inside(const Corner& c) {
  return c.value >= 0.0;
}

/// Where the edge from a to b crosses zero (a and b on opposite sides).
std::array<double, 2> crossing(const Corner& a, const Corner& b) {
  const double t = a.value / (a.value - b.value);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

}  // namespace

std::vector<Segment> zero_contour(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& values) {
  if (values.size() != x.size() * y.size()) {
    throw std::invalid_argument("zero_contour: the values do not fill the grid");
  }
  const auto at = [&](std::size_t i, std::size_t j) {
    return Corner{x[i], y[j], values[i * y.size() + j]};
  };
  std::vector<Segment> segments;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    for (std::size_t j = 0; j + 1 < y.size(); ++j) {
      // The corners in order around the cell, so that edge k joins corner k and k + 1.
      const std::array<Corner, 4> c{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      std::vector<std::array<double, 2>> points;
      for (std::size_t k = 0; k < 4; ++k) {
        const Corner &a = c[k], &b = c[(k + 1) % 4];
        if (inside(a) != inside(b)) points.push_back(crossing(a, b));
      }
      if (points.size() == 2) {
        segments.push_back({points[0][0], points[0][1], points[1][0], points[1][1]});
      } else if (points.size() == 4) {
        // A saddle: join each crossing to the next one around the cell or to the previous one,
        // whichever leaves the centre (the corners' mean) on its own side.
        const double centre = (c[0].value + c[1].value + c[2].value + c[3].value) / 4.0;
        const bool first_corner_alone = inside(c[0]) != (centre >= 0.0);
        const std::size_t shift = first_corner_alone ? 0 : 1;
        for (std::size_t s = 0; s < 2; ++s) {
          const auto& p = points[(2 * s + shift) % 4];
          const auto& q = points[(2 * s + shift + 3) % 4];
          segments.push_back({p[0], p[1], q[0], q[1]});
        }
      }
    }
  }
  return segments;
}

}  // namespace dmls::reports
