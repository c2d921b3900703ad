#pragma once
// What the laser sees of the bed from above: a raster recording, per pixel, which particle's
// surface a vertical ray through the pixel centre hits first.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace dmls::engine {

/// Recommended pixel: the mean particle radius divided by this. A disc then spans about 50
/// pixels, so its visible area is counted to a few per cent and a beam's power to better.
constexpr double kPixelsPerRadius = 4.0;

/// First-hit ownership of the bed's top surface, for the surface heat sources (the beam's power
/// lands on the particle it meets first) and for radiation from the exposed top. Pixels are squares
/// of side `pixel` on a lattice anchored at (x_min, y_min); the raster is the columns x rows block
/// of them covering the rectangle (the last column and row may reach past x_max and y_max). A pixel
/// belongs to the particle whose projected disc contains the pixel centre (boundary included) with
/// the highest surface point z_i + sqrt(r_i^2 - rho^2) there, rho the horizontal distance from the
/// centre; ties go to the lower index; -1 where no disc covers it. Particles do not move during a
/// thermal stage, so the view is built once, in O(particles x pixels per disc), by stamping the
/// particles' discs one after the other in index order: deterministic, no threads.
class TopView {
 public:
  /// Throws std::invalid_argument when pixel is not positive, the rectangle is empty or not
  /// finite, the raster would exceed 2^31 pixels, or a particle's position or radius is not
  /// finite.
  TopView(const Particles& particles, double x_min, double x_max, double y_min, double y_max,
          double pixel);

  /// The particle owning the pixel, or -1: nothing there, or the pixel lies outside the raster
  /// (any column and row of the lattice may be asked).
  std::int64_t owner(std::int64_t column, std::int64_t row) const {
    if (column < 0 || column >= columns_ || row < 0 || row >= rows_) return -1;
    return owner_[static_cast<std::size_t>(row * columns_ + column)];
  }

  std::int64_t columns() const { return columns_; }
  std::int64_t rows() const { return rows_; }
  double pixel() const { return pixel_; }
  double x_min() const { return x_min_; }
  double y_min() const { return y_min_; }
  /// The centre of a lattice column (row), m.
  double centre_x(std::int64_t column) const {
    return x_min_ + (static_cast<double>(column) + 0.5) * pixel_;
  }
  double centre_y(std::int64_t row) const {
    return y_min_ + (static_cast<double>(row) + 0.5) * pixel_;
  }

  /// Lattice columns (rows) whose centres lie in [lo, hi] along x (y), not clipped to the raster:
  /// first > last when there is none.
  struct IndexRange {
    std::int64_t first, last;
  };
  IndexRange columns_between(double lo, double hi) const { return between(lo, hi, x_min_); }
  IndexRange rows_between(double lo, double hi) const { return between(lo, hi, y_min_); }

  /// Per particle, m^2: the number of pixels it owns times the pixel area. Throws
  /// std::out_of_range when a pixel's owner is not below particle_count.
  std::vector<double> visible_area(std::size_t particle_count) const;

 private:
  IndexRange between(double lo, double hi, double origin) const;
  void stamp(std::int64_t index, const Vec3& centre, double radius, std::vector<double>& height);

  double x_min_ = 0.0;
  double y_min_ = 0.0;
  double pixel_ = 0.0;
  std::int64_t columns_ = 0;
  std::int64_t rows_ = 0;
  std::vector<std::int64_t> owner_;  // row-major, columns_ per row
};

}  // namespace dmls::engine
