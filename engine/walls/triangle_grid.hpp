#pragma once
// A uniform grid over the bounding boxes of a mesh's triangles.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/vec3.hpp"

namespace dmls::engine::walls_detail {

/// An axis-aligned box, bounds included.
struct Aabb {
  Vec3 lo;
  Vec3 hi;
};

inline bool overlaps(const Aabb& a, const Aabb& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y &&
         a.lo.z <= b.hi.z && b.lo.z <= a.hi.z;
}

/// The smallest box holding `box` and `p`.
inline Aabb enclose(const Aabb& box, const Vec3& p) {
  return {{std::min(box.lo.x, p.x), std::min(box.lo.y, p.y), std::min(box.lo.z, p.z)},
          {std::max(box.hi.x, p.x), std::max(box.hi.y, p.y), std::max(box.hi.z, p.z)}};
}

/// Finds the triangles near a query box in time proportional to their number, not the mesh's.
/// Built once from the triangles' boxes in the mesh's own frame; a translated mesh is queried by
/// shifting the query instead, so the grid never needs rebuilding. Each triangle is listed in
/// every cell its box overlaps, and a query reports it once, from the cell that holds the low
/// corner of its box's overlap with the query box, without a visited-set (no allocation).
class TriangleGrid {
 public:
  TriangleGrid() = default;
  /// `boxes` must not be empty.
  explicit TriangleGrid(std::vector<Aabb> boxes);

  /// The box enclosing every box.
  const Aabb& bounds() const { return bounds_; }

  /// Calls f(id) exactly once for each box that overlaps `query`, in a deterministic order.
  template <class F>
  void for_each_overlapping(const Aabb& query, F&& f) const {
    if (!overlaps(query, bounds_)) return;
    const Cell lo = cell_of(query.lo);
    const Cell hi = cell_of(query.hi);
    for (int z = lo.z; z <= hi.z; ++z) {
      for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) visit_cell({x, y, z}, query, f);
      }
    }
  }

 private:
  struct Cell {
    int x = 0;
    int y = 0;
    int z = 0;
    bool operator==(const Cell&) const = default;
  };

  void size_cells();
  void fill_cells();

  static int axis_cell(double p, double origin, double inv_size, int count) {
    return static_cast<int>(std::clamp(std::floor((p - origin) * inv_size), 0.0, count - 1.0));
  }
  Cell cell_of(const Vec3& p) const {
    return {axis_cell(p.x, bounds_.lo.x, inv_size_, nx_),
            axis_cell(p.y, bounds_.lo.y, inv_size_, ny_),
            axis_cell(p.z, bounds_.lo.z, inv_size_, nz_)};
  }
  std::size_t index(const Cell& c) const {
    return (static_cast<std::size_t>(c.z) * ny_ + c.y) * nx_ + c.x;
  }

  template <class F>
  void visit_cell(const Cell& cell, const Aabb& query, F& f) const {
    const std::size_t i = index(cell);
    for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) {
      const std::uint32_t id = items_[k];
      const Aabb& box = boxes_[id];
      if (!overlaps(box, query)) continue;
      const Vec3 low_corner{std::max(box.lo.x, query.lo.x), std::max(box.lo.y, query.lo.y),
                            std::max(box.lo.z, query.lo.z)};
      if (cell_of(low_corner) == cell) f(id);
    }
  }

  std::vector<Aabb> boxes_;
  Aabb bounds_;
  double inv_size_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  int nz_ = 1;
  std::vector<std::uint32_t> start_;  ///< items_ of cell i are [start_[i], start_[i + 1])
  std::vector<std::uint32_t> items_;
};

}  // namespace dmls::engine::walls_detail
