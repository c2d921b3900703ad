#pragma once
// A welded, two-sided triangle mesh wall with global face, edge and vertex features.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/vec3.hpp"
#include "engine/walls/triangle_grid.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

/// A wall of any shape, from CAD (an STL file) or built in code (a pyramid hopper): a welded,
/// manifold (each edge shared by at most two triangles), two-sided surface. Features are global,
/// so a sphere on an edge shared by two triangles makes one contact and its history follows that
/// edge: face ids are triangle ids [0, T), edge ids [T, T + E), vertex ids [T + E, T + E + V).
///
/// A sphere gets one touch per local minimum of its distance to the surface. A face touch is
/// always kept. An edge or vertex touch is kept only when every triangle containing that edge or
/// vertex has its own closest point there too (so none reports a face, nor a nearer edge or
/// vertex); ties go to the edge over the vertex, then to the lower id. Where the surface is flat,
/// a kept edge or vertex touch whose push is along a containing triangle's normal (the centre is
/// right above a shared edge or vertex) becomes the face touch of the lowest-id such triangle: a
/// sphere resting on a flat mesh feels one face contact, equal to a plane's, wherever it is.
class TriangleMesh {
 public:
  /// The most touches one call of touch() reports (the slots of a candidate's wall history).
  static constexpr int kMaxTouches = WallTouches::kCapacity;

  /// Builds the mesh from a triangle soup: corners[3k], corners[3k+1], corners[3k+2] are the
  /// corners of triangle k. Corners closer than 1e-6 of the bounding-box diagonal are welded
  /// into one vertex. Throws std::invalid_argument, with `name` (the file) in the message, for
  /// no triangles, non-finite corners, degenerate (zero-area) triangles or non-manifold edges.
  TriangleMesh(const std::vector<Vec3>& corners, std::string name);

  /// The same mesh moved by `offset`: its triangles in the same order, so features keep their ids
  /// (a recoater blade placed at each layer's height).
  TriangleMesh translated(const Vec3& offset) const;

  const std::string& name() const { return name_; }
  std::size_t triangle_count() const { return triangles_.size(); }
  std::size_t edge_count() const { return edges_.size(); }
  std::size_t vertex_count() const { return vertices_.size(); }
  const std::vector<Vec3>& vertices() const { return vertices_; }
  /// The axis-aligned box enclosing the mesh.
  const walls_detail::Aabb& bounds() const { return grid_.bounds(); }
  /// The vertex ids of triangle t, in the order of its corners.
  const std::array<std::uint32_t, 3>& triangle(std::size_t t) const { return triangles_[t].vertex; }
  /// The vertex ids of edge e, lower id first.
  const std::array<std::uint32_t, 2>& edge(std::size_t e) const { return edges_[e]; }
  /// The unit normal of triangle t, by the right-hand rule over its corners.
  const Vec3& normal(std::size_t t) const { return triangles_[t].normal; }

  std::uint32_t face_feature(std::uint32_t t) const { return t; }
  std::uint32_t edge_feature(std::uint32_t e) const {
    return static_cast<std::uint32_t>(triangles_.size()) + e;
  }
  std::uint32_t vertex_feature(std::uint32_t v) const {
    return static_cast<std::uint32_t>(triangles_.size() + edges_.size()) + v;
  }

  /// Replaces `out` with the touches within `reach` (see the class comment). Returns false when
  /// more than WallTouches::kCapacity touches were found; `out` then holds the first ones.
  bool touch(const Vec3& centre, double reach, WallTouches& out) const;

  /// The triangles whose bounding boxes overlap `box`, each once: the candidates of a query.
  template <class F>
  void for_each_triangle_near(const walls_detail::Aabb& box, F&& f) const {
    grid_.for_each_overlapping(box, std::forward<F>(f));
  }

 private:
  struct Triangle {
    Vec3 a, b, c;
    Vec3 normal;
    double size2 = 0.0;  ///< squared longest side, the scale of its flatness tolerance
    std::array<std::uint32_t, 3> vertex{};
    std::array<std::uint32_t, 3> edge{};  ///< edges a-b, b-c, c-a
  };
  /// The closest point of one triangle, with the global feature holding it.
  struct Candidate {
    WallTouch touch;
    int dimension = 2;  ///< 2 face, 1 edge, 0 vertex
  };

  void build_triangles(const std::vector<Vec3>& corners);
  void build_edges();
  void build_vertex_fans();

  Candidate closest(std::uint32_t t, const Vec3& centre) const;
  std::span<const std::uint32_t> triangles_containing(std::uint32_t feature) const;
  bool dominated(const Candidate& c, const Vec3& centre) const;
  WallTouch as_face_if_flat(const Candidate& c, const Vec3& centre) const;

  std::string name_;
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
  std::vector<std::array<std::uint32_t, 2>> edges_;
  std::vector<std::uint32_t> edge_triangles_;  ///< 2 per edge, ascending; kNone on open edges
  std::vector<std::uint32_t> fan_start_;       ///< triangles of vertex v: fan_[fan_start_[v]...]
  std::vector<std::uint32_t> fan_;
  walls_detail::TriangleGrid grid_;
};

}  // namespace dmls::engine
