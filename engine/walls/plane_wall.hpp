#pragma once
// An infinite one-sided plane.

#include "engine/vec3.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

/// An infinite plane that bounds the domain on one side: a build plate, or a side of a domain too
/// large to model as a box. It is one-sided, so a centre that crossed it (a step too large, a
/// wall moving onto a particle) gets a negative distance and is pushed back rather than lost.
class PlaneWall {
 public:
  /// The most touches one call of touch() reports (the slots of a candidate's wall history).
  static constexpr int kMaxTouches = 1;

  /// `normal` points into the domain; it is normalised here. Throws std::invalid_argument for a
  /// zero or non-finite normal.
  PlaneWall(const Vec3& point, const Vec3& normal);

  const Vec3& point() const { return point_; }
  const Vec3& normal() const { return normal_; }

  /// Replaces `out` with the plane's touch when the centre's signed distance is below `reach`.
  bool touch(const Vec3& centre, double reach, WallTouches& out) const {
    out.clear();
    const double distance = dot(centre - point_, normal_);
    if (distance >= reach) return true;
    return out.push({centre - distance * normal_, normal_, distance, 0});
  }

 private:
  Vec3 point_;
  Vec3 normal_;
};

}  // namespace dmls::engine
