#pragma once
// A uniform grid of cells over a set of points, for finding neighbours in O(N).
//
// Points are binned by a counting sort, so each cell's members are contiguous and in ascending
// index order. The grid covers the points' bounding box; the cell count is capped so that a few
// far-flung points cannot make it huge (cells then simply hold more points).

#include <array>
#include <cstdint>
#include <vector>

#include "engine/vec3.hpp"

namespace dmls::engine {

class CellGrid {
 public:
  /// Bins `points` into cells whose edge is at least `min_cell_size`.
  CellGrid(const std::vector<Vec3>& points, double min_cell_size);

  std::array<int, 3> cell_of(const Vec3& point) const;
  /// The points' indices in cell order: each cell's run is contiguous and ascending.
  const std::vector<std::uint32_t>& members() const { return members_; }
  /// Calls visit(j) for every point j in the 27 cells around `cell`.
  template <class Visit>
  void for_each_near(const std::array<int, 3>& cell, Visit&& visit) const {
    for_each_near_slot(cell, [&](std::uint32_t k) { visit(members_[k]); });
  }
  /// Calls visit(k) for the place k in members() of every point in the 27 cells around `cell`.
  template <class Visit>
  void for_each_near_slot(const std::array<int, 3>& cell, Visit&& visit) const {
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cell[2] + dz;
      if (z < 0 || z >= dims_[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cell[1] + dy;
        if (y < 0 || y >= dims_[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cell[0] + dx;
          if (x < 0 || x >= dims_[0]) continue;
          const std::size_t c = index(x, y, z);
          for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) visit(k);
        }
      }
    }
  }

 private:
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_[1]) +
            static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(dims_[0]) +
           static_cast<std::size_t>(x);
  }

  Vec3 origin_;
  double inverse_size_ = 0.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> members_;
};

}  // namespace dmls::engine
