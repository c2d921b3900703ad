#pragma once
// A conical hopper surface.

#include "engine/vec3.hpp"
#include "engine/walls/meridian.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

/// The lateral surface of a cone frustum around an axis, radius r0 at axial position a0 and r1
/// at a1: a conical hopper or funnel holding particles. The closest point is exact (the closest
/// point of the generating segment in the centre's meridian half-plane), the two rim circles are
/// edge features, and either radius may be 0 (a closed apex). Thin and two-sided, so powder that
/// spills over the rim slides down the outside.
class FrustumWall {
 public:
  /// The most touches one call of touch() reports (the slots of a candidate's wall history).
  static constexpr int kMaxTouches = 1;

  static constexpr std::uint32_t kSurface = walls_detail::MeridianSegment::kSurface;
  static constexpr std::uint32_t kRim0 = walls_detail::MeridianSegment::kRim0;
  static constexpr std::uint32_t kRim1 = walls_detail::MeridianSegment::kRim1;

  /// `axis` is normalised here; a0 and a1 are positions along it from `axis_point`. Throws
  /// std::invalid_argument for a zero axis, a0 >= a1, a negative radius or two zero radii.
  FrustumWall(const Vec3& axis_point, const Vec3& axis, double r0, double a0, double r1, double a1);

  /// Replaces `out` with the touch of the closest surface point when it is within `reach`.
  bool touch(const Vec3& centre, double reach, WallTouches& out) const {
    out.clear();
    const WallTouch t = surface_.closest(centre);
    return t.distance >= reach || out.push(t);
  }

 private:
  walls_detail::MeridianSegment surface_;
};

}  // namespace dmls::engine
