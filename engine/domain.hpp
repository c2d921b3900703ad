#pragma once
// The box a DemSystem's particles live in.

#include <limits>

#include "engine/vec3.hpp"

namespace dmls::engine {

/// An axis-aligned box; a particle whose centre leaves it is removed at the end of that step
/// (DemSystem::departures), whatever the neighbour skin: removal is part of the physics (the
/// overflow a recoater pushes powder into), so it must not wait for the lists' upkeep.
struct Domain {
  Vec3 low{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};
  Vec3 high{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  bool contains(const Vec3& p) const {
    return p.x >= low.x && p.x <= high.x && p.y >= low.y && p.y <= high.y && p.z >= low.z &&
           p.z <= high.z;
  }
};

}  // namespace dmls::engine
