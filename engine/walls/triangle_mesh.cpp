#include "engine/walls/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "engine/walls/closest_point.hpp"
#include "engine/walls/triangle_closest_point.hpp"

namespace dmls::engine {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
/// Corners closer than this fraction of the bounding-box diagonal are one vertex: enough to join
/// corners an exporter rounded differently, far below any real feature of a wall.
constexpr double kWeldRelative = 1e-6;
/// A kept edge or vertex touch whose push is along a containing face's normal to within this
/// (relative to the push length and the face's size) is the face's touch: the centre is over a
/// shared edge or vertex, off it only by rounding.
constexpr double kFlatTolerance = 1e-9;

[[noreturn]] void reject(const std::string& name, const std::string& problem) {
  throw std::invalid_argument("mesh '" + name + "': " + problem);
}

std::string describe(const Vec3& p) {
  std::ostringstream text;
  text << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return text.str();
}

void check_soup(const std::vector<Vec3>& corners, const std::string& name) {
  if (corners.empty()) reject(name, "the mesh has no triangles");
  if (corners.size() % 3 != 0)
    reject(name, std::to_string(corners.size()) + " corners do not make whole triangles");
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (!std::isfinite(norm2(corners[i])))
      reject(name, "corner " + std::to_string(i) + " is not finite: " + describe(corners[i]));
  }
}

double weld_tolerance(const std::vector<Vec3>& corners) {
  walls_detail::Aabb box{corners.front(), corners.front()};
  for (const Vec3& p : corners) box = walls_detail::enclose(box, p);
  return kWeldRelative * norm(box.hi - box.lo);
}

struct Welded {
  std::vector<Vec3> vertices;
  std::vector<std::uint32_t> of_corner;
};

/// Joins each corner to the lowest-numbered earlier vertex within `tolerance`, found through a
/// hash of cells of that size (its 27 neighbour cells hold every candidate).
Welded weld(const std::vector<Vec3>& corners, double tolerance) {
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
    }
  };
  const double inv = tolerance > 0.0 ? 1.0 / tolerance : 0.0;
  const Vec3 origin = corners.front();
  const auto key_of = [&](const Vec3& p) {
    const Vec3 r = (p - origin) * inv;
    return Key{static_cast<std::int64_t>(std::floor(r.x)),
               static_cast<std::int64_t>(std::floor(r.y)),
               static_cast<std::int64_t>(std::floor(r.z))};
  };
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> cells;
  Welded welded;
  welded.of_corner.reserve(corners.size());
  for (const Vec3& p : corners) {
    const Key key = key_of(p);
    std::uint32_t match = kNone;
    for (int i = 0; i < 27; ++i) {
      const auto cell =
          cells.find({key[0] + i % 3 - 1, key[1] + i / 3 % 3 - 1, key[2] + i / 9 - 1});
      if (cell == cells.end()) continue;
      for (const std::uint32_t v : cell->second) {
        if (norm2(welded.vertices[v] - p) <= tolerance * tolerance) match = std::min(match, v);
      }
    }
    if (match == kNone) {
      match = static_cast<std::uint32_t>(welded.vertices.size());
      welded.vertices.push_back(p);
      cells[key].push_back(match);
    }
    welded.of_corner.push_back(match);
  }
  return welded;
}

/// The touches of one query, with the feature each was found on (a flat edge or vertex becomes a
/// face touch, but later triangles reaching the same edge or vertex must still find it).
class TouchCollector {
 public:
  explicit TouchCollector(WallTouches& out) : out_(out) { out_.clear(); }

  bool has(std::uint32_t source) const {
    return std::find(source_, source_ + out_.count, source) != source_ + out_.count;
  }
  /// True when a touch at the same point with the same push is already there: a point on the
  /// shared edge of two coplanar triangles, which rounding may place inside both faces.
  bool repeats(const WallTouch& touch, double tolerance) const {
    for (int k = 0; k < out_.count; ++k) {
      const WallTouch& other = out_.items[k];
      if (norm2(other.point - touch.point) <= tolerance * tolerance &&
          dot(other.normal, touch.normal) >= 1.0 - 1e-9) {
        return true;
      }
    }
    return false;
  }
  bool add(std::uint32_t source, const WallTouch& touch) {
    if (!out_.push(touch)) return false;
    source_[out_.count - 1] = source;
    return true;
  }

 private:
  WallTouches& out_;
  std::uint32_t source_[WallTouches::kCapacity] = {};
};

}  // namespace

TriangleMesh::TriangleMesh(const std::vector<Vec3>& corners, std::string name)
    : name_(std::move(name)) {
  build_triangles(corners);
  build_edges();
  build_vertex_fans();
  std::vector<walls_detail::Aabb> boxes;
  boxes.reserve(triangles_.size());
  for (const Triangle& t : triangles_)
    boxes.push_back(walls_detail::enclose(walls_detail::enclose({t.a, t.a}, t.b), t.c));
  grid_ = walls_detail::TriangleGrid(std::move(boxes));
}

TriangleMesh TriangleMesh::translated(const Vec3& offset) const {
  std::vector<Vec3> corners;
  corners.reserve(3 * triangles_.size());
  for (const Triangle& t : triangles_) {
    for (const Vec3& corner : {t.a, t.b, t.c}) corners.push_back(corner + offset);
  }
  return TriangleMesh(corners, name_);
}

void TriangleMesh::build_triangles(const std::vector<Vec3>& corners) {
  check_soup(corners, name_);
  const double tolerance = weld_tolerance(corners);
  Welded welded = weld(corners, tolerance);
  vertices_ = std::move(welded.vertices);
  triangles_.resize(corners.size() / 3);
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    Triangle& tri = triangles_[t];
    tri.vertex = {welded.of_corner[3 * t], welded.of_corner[3 * t + 1],
                  welded.of_corner[3 * t + 2]};
    tri.a = vertices_[tri.vertex[0]];
    tri.b = vertices_[tri.vertex[1]];
    tri.c = vertices_[tri.vertex[2]];
    tri.size2 = std::max({norm2(tri.b - tri.a), norm2(tri.c - tri.b), norm2(tri.a - tri.c)});
    const Vec3 n = cross(tri.b - tri.a, tri.c - tri.a);
    // Zero area within the weld tolerance: the height over the longest side is below it.
    if (!(norm(n) > tolerance * std::sqrt(tri.size2)))
      reject(name_, "triangle " + std::to_string(t) + " is degenerate (zero area), corners " +
                        describe(corners[3 * t]) + ", " + describe(corners[3 * t + 1]) + ", " +
                        describe(corners[3 * t + 2]));
    tri.normal = n * (1.0 / norm(n));
  }
}

void TriangleMesh::build_edges() {
  struct Side {
    std::uint64_t key;  ///< lower vertex id << 32 | higher vertex id
    std::uint32_t triangle;
    std::uint32_t local;
  };
  std::vector<Side> sides;
  sides.reserve(3 * triangles_.size());
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint64_t u = triangles_[t].vertex[k];
      const std::uint64_t v = triangles_[t].vertex[(k + 1) % 3];
      sides.push_back({std::min(u, v) << 32 | std::max(u, v), t, k});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
  });
  for (std::size_t i = 0, j = 0; i < sides.size(); i = j) {
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const std::array<std::uint32_t, 2> ends{static_cast<std::uint32_t>(sides[i].key >> 32),
                                            static_cast<std::uint32_t>(sides[i].key)};
    if (j - i > 2)
      reject(name_, "non-manifold edge " + describe(vertices_[ends[0]]) + " - " +
                        describe(vertices_[ends[1]]) + " is shared by " + std::to_string(j - i) +
                        " triangles (at most 2 allowed)");
    const auto e = static_cast<std::uint32_t>(edges_.size());
    edges_.push_back(ends);
    edge_triangles_.push_back(sides[i].triangle);
    edge_triangles_.push_back(j - i == 2 ? sides[i + 1].triangle : kNone);
    for (std::size_t k = i; k < j; ++k) triangles_[sides[k].triangle].edge[sides[k].local] = e;
  }
}

void TriangleMesh::build_vertex_fans() {
  fan_start_.assign(vertices_.size() + 1, 0);
  for (const Triangle& t : triangles_)
    for (const std::uint32_t v : t.vertex) ++fan_start_[v + 1];
  for (std::size_t v = 1; v < fan_start_.size(); ++v) fan_start_[v] += fan_start_[v - 1];
  fan_.resize(fan_start_.back());
  std::vector<std::uint32_t> next(fan_start_.begin(), fan_start_.end() - 1);
  for (std::uint32_t t = 0; t < triangles_.size(); ++t)
    for (const std::uint32_t v : triangles_[t].vertex) fan_[next[v]++] = t;
}

bool TriangleMesh::touch(const Vec3& centre, double reach, WallTouches& out) const {
  TouchCollector found(out);
  bool fits = true;
  const Vec3 r{reach, reach, reach};
  grid_.for_each_overlapping({centre - r, centre + r}, [&](std::uint32_t t) {
    if (!fits) return;
    const Candidate c = closest(t, centre);
    if (!(c.touch.distance < reach)) return;
    const std::uint32_t source = c.touch.feature;
    if (c.dimension != 2 && (found.has(source) || dominated(c, centre))) return;
    const WallTouch touch = c.dimension == 2 ? c.touch : as_face_if_flat(c, centre);
    if (found.repeats(touch, 1e-9 * reach)) return;
    fits = found.add(source, touch);
  });
  return fits;
}

TriangleMesh::Candidate TriangleMesh::closest(std::uint32_t t, const Vec3& centre) const {
  using walls_detail::TriangleRegion;
  const Triangle& tri = triangles_[t];
  const walls_detail::TrianglePoint p =
      walls_detail::closest_on_triangle(centre, tri.a, tri.b, tri.c);
  if (p.region == TriangleRegion::face)
    return {walls_detail::face_touch(centre, tri.a, tri.normal, face_feature(t)), 2};
  // Regions 1-3 are the vertices a, b, c; 4-6 the edges a-b, b-c, c-a.
  const int region = static_cast<int>(p.region);
  const bool on_vertex = region <= 3;
  const std::uint32_t feature =
      on_vertex ? vertex_feature(tri.vertex[region - 1]) : edge_feature(tri.edge[region - 4]);
  return {walls_detail::touch_towards(centre, p.point, tri.normal, feature), on_vertex ? 0 : 1};
}

std::span<const std::uint32_t> TriangleMesh::triangles_containing(std::uint32_t feature) const {
  const std::uint32_t edge = feature - static_cast<std::uint32_t>(triangles_.size());
  if (edge < edges_.size()) {
    const std::uint32_t* pair = &edge_triangles_[2 * edge];
    return {pair, pair[1] == kNone ? 1u : 2u};
  }
  const std::uint32_t v = edge - static_cast<std::uint32_t>(edges_.size());
  return {fan_.data() + fan_start_[v], fan_start_[v + 1] - fan_start_[v]};
}

bool TriangleMesh::dominated(const Candidate& c, const Vec3& centre) const {
  const auto precedes = [](const Candidate& x, const Candidate& y) {
    if (x.touch.distance != y.touch.distance) return x.touch.distance < y.touch.distance;
    if (x.dimension != y.dimension) return x.dimension > y.dimension;
    return x.touch.feature < y.touch.feature;
  };
  for (const std::uint32_t t : triangles_containing(c.touch.feature)) {
    const Candidate other = closest(t, centre);
    if (other.dimension == 2) return true;
    if (other.touch.feature != c.touch.feature && precedes(other, c)) return true;
  }
  return false;
}

WallTouch TriangleMesh::as_face_if_flat(const Candidate& c, const Vec3& centre) const {
  const Vec3 push = centre - c.touch.point;
  for (const std::uint32_t t : triangles_containing(c.touch.feature)) {
    const Triangle& tri = triangles_[t];
    const Vec3 lateral = push - dot(push, tri.normal) * tri.normal;
    if (norm2(lateral) <= kFlatTolerance * kFlatTolerance * (norm2(push) + tri.size2))
      return walls_detail::face_touch(centre, tri.a, tri.normal, face_feature(t));
  }
  return c.touch;
}

}  // namespace dmls::engine
