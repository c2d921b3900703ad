#pragma once
// An axis-aligned box: a container or a solid obstacle.

#include <initializer_list>

#include "engine/vec3.hpp"
#include "engine/walls/closest_point.hpp"
#include "engine/walls/containment.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

/// An axis-aligned box between two corners, either holding the particles (the powder bed's walls
/// and plate, a chamber) or keeping them out (a solid block). Both roles are one-sided: a
/// container pushes every centre inwards, even one that escaped, and an obstacle pushes a
/// centre that got inside out through its nearest face, with a negative distance.
///
/// Feature ids are base-3 codes side_x + 3 side_y + 9 side_z (side 0 / 1 / 2: at the min face /
/// between / at the max face), so each face, edge and corner has its own id and a contact's
/// history follows the feature it is on. 13 (the interior) is never reported.
class BoxWall {
 public:
  /// The most touches one call of touch() reports: a container thinner than a particle touches
  /// all six faces (the slots of a candidate's wall history).
  static constexpr int kMaxTouches = 6;

  /// Throws std::invalid_argument unless max exceeds min in every axis.
  BoxWall(const Vec3& min, const Vec3& max, Containment role);

  const Vec3& min() const { return min_; }
  const Vec3& max() const { return max_; }
  Containment role() const { return role_; }

  /// Replaces `out` with the touches within `reach`: for a container one per face (up to 6), for
  /// an obstacle one at the closest surface point.
  bool touch(const Vec3& centre, double reach, WallTouches& out) const {
    out.clear();
    return role_ == Containment::container ? touch_inside(centre, reach, out)
                                           : touch_outside(centre, reach, out);
  }

  /// The feature id of the face normal to `axis` (0, 1, 2) at its max (or min) end.
  static constexpr std::uint32_t face_feature(int axis, bool at_max) {
    constexpr std::uint32_t kWeight[3] = {1, 3, 9};
    return at_max ? 13 + kWeight[axis] : 13 - kWeight[axis];
  }

 private:
  static double& coordinate(Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
  static double coordinate(const Vec3& v, int axis) {
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
  }
  static Vec3 axis_vector(int axis, double sign) {
    Vec3 v;
    coordinate(v, axis) = sign;
    return v;
  }
  /// The point of the face (axis, at_max) opposite `inside_point`, a point of the closed box.
  Vec3 on_face(Vec3 inside_point, int axis, bool at_max) const {
    coordinate(inside_point, axis) = coordinate(at_max ? max_ : min_, axis);
    return inside_point;
  }
  Vec3 clamped(const Vec3& p) const {
    return {walls_detail::clamp_to(p.x, min_.x, max_.x).value,
            walls_detail::clamp_to(p.y, min_.y, max_.y).value,
            walls_detail::clamp_to(p.z, min_.z, max_.z).value};
  }
  /// How far the centre is inside the box from face (axis, at_max); negative once past it.
  double depth(const Vec3& centre, int axis, bool at_max) const {
    return at_max ? coordinate(max_, axis) - coordinate(centre, axis)
                  : coordinate(centre, axis) - coordinate(min_, axis);
  }

  bool touch_inside(const Vec3& centre, double reach, WallTouches& out) const {
    const Vec3 inside = clamped(centre);
    for (int axis = 0; axis < 3; ++axis) {
      for (const bool at_max : {false, true}) {
        const double d = depth(centre, axis, at_max);
        if (d >= reach) continue;
        const WallTouch t{on_face(inside, axis, at_max), axis_vector(axis, at_max ? -1.0 : 1.0), d,
                          face_feature(axis, at_max)};
        if (!out.push(t)) return false;
      }
    }
    return true;
  }

  bool touch_outside(const Vec3& centre, double reach, WallTouches& out) const {
    const walls_detail::Clamped x = walls_detail::clamp_to(centre.x, min_.x, max_.x);
    const walls_detail::Clamped y = walls_detail::clamp_to(centre.y, min_.y, max_.y);
    const walls_detail::Clamped z = walls_detail::clamp_to(centre.z, min_.z, max_.z);
    const std::uint32_t feature = x.side + 3 * y.side + 9 * z.side;
    const WallTouch t = feature == 13 ? nearest_face_from_inside(centre)
                                      : walls_detail::touch_towards(
                                            centre, {x.value, y.value, z.value}, {}, feature);
    return t.distance >= reach || out.push(t);
  }

  /// A centre inside (or on) the solid leaves through its nearest face; ties go to the first
  /// face in the order -x, +x, -y, +y, -z, +z so the choice is deterministic.
  WallTouch nearest_face_from_inside(const Vec3& centre) const {
    int best_axis = 0;
    bool best_max = false;
    for (int axis = 0; axis < 3; ++axis) {
      for (const bool at_max : {false, true}) {
        if (depth(centre, axis, at_max) < depth(centre, best_axis, best_max)) {
          best_axis = axis;
          best_max = at_max;
        }
      }
    }
    return {on_face(centre, best_axis, best_max), axis_vector(best_axis, best_max ? 1.0 : -1.0),
            -depth(centre, best_axis, best_max), face_feature(best_axis, best_max)};
  }

  Vec3 min_;
  Vec3 max_;
  Containment role_;
};

}  // namespace dmls::engine
