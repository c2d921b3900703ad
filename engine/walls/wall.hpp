#pragma once
// A wall of the simulation: a geometry and how it moves.

#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <variant>

#include "engine/vec3.hpp"
#include "engine/walls/box_wall.hpp"
#include "engine/walls/cylinder_wall.hpp"
#include "engine/walls/frustum_wall.hpp"
#include "engine/walls/plane_wall.hpp"
#include "engine/walls/rectangle_wall.hpp"
#include "engine/walls/triangle_mesh.hpp"

namespace dmls::engine {

/// Every wall geometry. Each has `bool touch(const Vec3& centre, double reach, WallTouches&)
/// const` in its own frame; a variant (not virtual calls) lets a kernel dispatch once per wall
/// and then run a loop the compiler can inline.
using WallGeometry =
    std::variant<PlaneWall, RectangleWall, BoxWall, CylinderWall, FrustumWall, TriangleMesh>;

/// A wall as the contact kernels see it: a geometry fixed in its own frame plus a rigid
/// translation at constant velocity (a recoater blade sweeping the bed), an optional removal
/// time (a hopper gate opening) and the material its contacts use. Moving the frame rather than
/// the geometry keeps a mesh's search grid valid for the whole run: a kernel queries
/// `geometry.touch(centre - translation(t), ...)` and adds translation(t) to any touch point it
/// needs in world coordinates (normals and distances do not change).
struct Wall {
  WallGeometry geometry;
  Vec3 velocity = {};  ///< constant translational velocity, m/s; the wall is at rest at t = 0
  /// The wall takes part in contacts for t < removal_time, and is gone from then on.
  double removal_time = std::numeric_limits<double>::infinity();
  std::int32_t material = 0;  ///< index into the simulation's materials
  /// A wall held at a fixed temperature (K) conducts heat to the particles touching it (the build
  /// plate, the hot and cold walls of a conduction test); without one the wall is adiabatic.
  std::optional<double> temperature = std::nullopt;

  /// How far the wall has moved from its geometry's position at time t.
  Vec3 translation(double t) const { return velocity * t; }
  bool active(double t) const { return t < removal_time; }
  /// The velocity of the wall's material at a contact point, for the relative sliding speed.
  /// Translation only, so it is the same everywhere; the point is part of the contract so that
  /// rotating walls can be added without touching the contact code.
  Vec3 velocity_at(const Vec3& /*point*/) const { return velocity; }
};

/// Calls f with the wall's concrete geometry (dispatch once, then loop over particles).
template <class F>
decltype(auto) visit_geometry(const Wall& wall, F&& f) {
  return std::visit(std::forward<F>(f), wall.geometry);
}

}  // namespace dmls::engine
