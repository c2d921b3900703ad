#pragma once
// A finite circular cylinder: an open tube holding particles, or a closed solid keeping them out.

#include "engine/vec3.hpp"
#include "engine/walls/closest_point.hpp"
#include "engine/walls/containment.hpp"
#include "engine/walls/meridian.hpp"
#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

/// A cylinder of given radius around an axis, between axial positions a0 < a1. As a container it
/// is the lateral surface only, an open tube (a build chamber, a feed tube), thin and two-sided
/// like a FrustumWall. As an obstacle it is a closed solid (a pillar, a pin) with flat caps; a
/// centre that got inside leaves through the nearest surface with a negative distance. The rim
/// circles are edge features in both roles, so a particle rolling over a rim gets its own
/// contact history there.
class CylinderWall {
 public:
  /// The most touches one call of touch() reports (the slots of a candidate's wall history).
  static constexpr int kMaxTouches = 1;

  static constexpr std::uint32_t kLateral = walls_detail::MeridianSegment::kSurface;
  static constexpr std::uint32_t kRim0 = walls_detail::MeridianSegment::kRim0;
  static constexpr std::uint32_t kRim1 = walls_detail::MeridianSegment::kRim1;
  static constexpr std::uint32_t kCap0 = 3;  ///< obstacle only: the flat end at a0
  static constexpr std::uint32_t kCap1 = 4;  ///< obstacle only: the flat end at a1

  /// `axis` is normalised here; a0 and a1 are positions along it from `axis_point`. Throws
  /// std::invalid_argument for a zero axis, a non-positive radius or a0 >= a1.
  CylinderWall(const Vec3& axis_point, const Vec3& axis, double radius, double a0, double a1,
               Containment role);

  Containment role() const { return role_; }

  /// Replaces `out` with the touch of the closest surface point when it is within `reach`.
  bool touch(const Vec3& centre, double reach, WallTouches& out) const {
    out.clear();
    const WallTouch t =
        role_ == Containment::container ? tube_.closest(centre) : closest_on_solid(centre);
    return t.distance >= reach || out.push(t);
  }

 private:
  using Meridian = walls_detail::AxialFrame::Meridian;

  WallTouch closest_on_solid(const Vec3& centre) const {
    const Meridian m = tube_.frame().meridian(centre);
    const walls_detail::Clamped rho = walls_detail::clamp_to(m.rho, 0.0, radius_);
    const walls_detail::Clamped a = walls_detail::clamp_to(m.a, a0_, a1_);
    if (rho.side == 1 && a.side == 1) return leave_solid(m);
    const std::uint32_t end = a.side == 0 ? 0 : 1;
    const std::uint32_t feature = a.side == 1     ? kLateral
                                  : rho.side == 1 ? kCap0 + end
                                                  : kRim0 + end;
    return walls_detail::touch_towards(centre, tube_.frame().point(m, rho.value, a.value), m.radial,
                                       feature);
  }

  /// A centre inside (or on) the solid leaves through the nearest of the lateral surface and the
  /// two caps, preferred in that order on ties.
  WallTouch leave_solid(const Meridian& m) const {
    const walls_detail::AxialFrame& f = tube_.frame();
    const double lateral = radius_ - m.rho;
    const double cap0 = m.a - a0_;
    const double cap1 = a1_ - m.a;
    if (lateral <= cap0 && lateral <= cap1)
      return {f.point(m, radius_, m.a), m.radial, -lateral, kLateral};
    if (cap0 <= cap1) return {f.point(m, m.rho, a0_), -f.axis(), -cap0, kCap0};
    return {f.point(m, m.rho, a1_), f.axis(), -cap1, kCap1};
  }

  walls_detail::MeridianSegment tube_;
  double radius_;
  double a0_;
  double a1_;
  Containment role_;
};

}  // namespace dmls::engine
