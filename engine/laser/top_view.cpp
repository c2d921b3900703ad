#include "top_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace dmls::engine {

namespace {

// Relative slack in the pixel count, so a rectangle exactly six pixels wide gets six columns
// although its width over the pixel is not exactly 6 in floating point.
constexpr double kFitTolerance = 1e-9;
// The largest raster: 2^31 owners already take 16 GB.
constexpr double kMaxPixels = 2147483648.0;
// Lattice indices are clamped to this before conversion, which keeps far-away coordinates from
// overflowing the integer.
constexpr double kIndexLimit = 1e18;

[[noreturn]] void reject(std::string_view message) {
  throw std::invalid_argument(fmt::format("top view: {}", message));
}

void require_increasing(double lo, double hi, std::string_view axis) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) {
    reject(fmt::format("the rectangle's {0} range [{1}, {2}] must be finite and non-empty", axis,
                       lo, hi));
  }
}

std::int64_t pixels_across(double lo, double hi, double pixel) {
  return std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil((hi - lo) / pixel - kFitTolerance)));
}

std::int64_t to_index(double lattice_coordinate) {
  return static_cast<std::int64_t>(std::clamp(lattice_coordinate, -kIndexLimit, kIndexLimit));
}

}  // namespace

TopView::TopView(const Particles& particles, double x_min, double x_max, double y_min, double y_max,
                 double pixel)
    : x_min_(x_min), y_min_(y_min), pixel_(pixel) {
  if (!std::isfinite(pixel) || !(pixel > 0.0)) {
    reject(fmt::format("pixel must be positive and finite (got {})", pixel));
  }
  require_increasing(x_min, x_max, "x");
  require_increasing(y_min, y_max, "y");
  if ((x_max - x_min) / pixel * ((y_max - y_min) / pixel) > kMaxPixels) {
    reject(fmt::format("a {} m pixel makes more than {} pixels; use a coarser one", pixel,
                       kMaxPixels));
  }
  columns_ = pixels_across(x_min, x_max, pixel);
  rows_ = pixels_across(y_min, y_max, pixel);
  const auto size = static_cast<std::size_t>(columns_ * rows_);
  owner_.assign(size, -1);
  std::vector<double> height(size, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Vec3& c = particles.position[i];
    const double r = particles.radius[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || !std::isfinite(r)) {
      reject(fmt::format("particle {} has a non-finite position or radius", i));
    }
    stamp(static_cast<std::int64_t>(i), c, r, height);
  }
}

TopView::IndexRange TopView::between(double lo, double hi, double origin) const {
  return {to_index(std::ceil((lo - origin) / pixel_ - 0.5)),
          to_index(std::floor((hi - origin) / pixel_ - 0.5))};
}

void TopView::stamp(std::int64_t index, const Vec3& centre, double radius,
                    std::vector<double>& height) {
  const IndexRange cols = columns_between(centre.x - radius, centre.x + radius);
  const IndexRange rows = rows_between(centre.y - radius, centre.y + radius);
  const double r2 = radius * radius;
  for (std::int64_t row = std::max<std::int64_t>(rows.first, 0);
       row <= std::min(rows.last, rows_ - 1); ++row) {
    const double dy = centre_y(row) - centre.y;
    for (std::int64_t col = std::max<std::int64_t>(cols.first, 0);
         col <= std::min(cols.last, columns_ - 1); ++col) {
      const double dx = centre_x(col) - centre.x;
      const double rho2 = dx * dx + dy * dy;
      if (rho2 > r2) continue;
      const double top = centre.z + std::sqrt(r2 - rho2);
      const auto k = static_cast<std::size_t>(row * columns_ + col);
      // Strictly higher only: the earlier (lower) index keeps a tie.
      if (top > height[k]) {
        height[k] = top;
        owner_[k] = index;
      }
    }
  }
}

std::vector<double> TopView::visible_area(std::size_t particle_count) const {
  std::vector<std::int64_t> pixels(particle_count, 0);
  for (const std::int64_t o : owner_) {
    if (o < 0) continue;
    if (static_cast<std::size_t>(o) >= particle_count) {
      throw std::out_of_range(fmt::format(
          "top view: pixel owner {} is not below the particle count {}", o, particle_count));
    }
    ++pixels[static_cast<std::size_t>(o)];
  }
  std::vector<double> area(particle_count);
  for (std::size_t i = 0; i < particle_count; ++i) {
    area[i] = static_cast<double>(pixels[i]) * pixel_ * pixel_;
  }
  return area;
}

}  // namespace dmls::engine
