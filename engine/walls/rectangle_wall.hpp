#pragma once
// A bounded, two-sided planar rectangle.

#include "engine/vec3.hpp"
#include "engine/walls/closest_point.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

/// A thin rectangular plate that particles can meet from either side and round its rim: a
/// recoater blade, a baffle, a gate. Its feature ids follow the closest point onto the face, each
/// of the 4 edges and each of the 4 corners, so a particle sliding off the face onto an edge
/// starts a fresh tangential history: id = side_u + 3 side_v, with side 0 / 1 / 2 for below /
/// within / above the half-extent along that axis (4 is the face).
class RectangleWall {
 public:
  /// The most touches one call of touch() reports (the slots of a candidate's wall history).
  static constexpr int kMaxTouches = 1;

  /// `axis_u` and `axis_v` span the plane and are normalised here; their half-extents are
  /// measured along them. Throws std::invalid_argument for zero, non-orthogonal axes or
  /// non-positive half-extents.
  RectangleWall(const Vec3& centre, const Vec3& axis_u, const Vec3& axis_v, double half_u,
                double half_v);

  static constexpr std::uint32_t kFaceFeature = 4;

  const Vec3& centre() const { return centre_; }
  const Vec3& normal() const { return normal_; }

  /// Replaces `out` with the touch of the rectangle's closest point when it is within `reach`.
  bool touch(const Vec3& centre, double reach, WallTouches& out) const {
    out.clear();
    const Vec3 r = centre - centre_;
    const walls_detail::Clamped u = walls_detail::clamp_to(dot(r, u_), -half_u_, half_u_);
    const walls_detail::Clamped v = walls_detail::clamp_to(dot(r, v_), -half_v_, half_v_);
    const std::uint32_t feature = u.side + 3 * v.side;
    const WallTouch t = feature == kFaceFeature
                            ? walls_detail::face_touch(centre, centre_, normal_, feature)
                            : walls_detail::touch_towards(
                                  centre, centre_ + u.value * u_ + v.value * v_, normal_, feature);
    if (t.distance >= reach) return true;
    return out.push(t);
  }

 private:
  Vec3 centre_;
  Vec3 u_;
  Vec3 v_;
  Vec3 normal_;
  double half_u_;
  double half_v_;
};

}  // namespace dmls::engine
