#include "conduction_stability.hpp"

#include <algorithm>

#include "engine/walls/wall_touch.hpp"

namespace dmls::engine {

namespace {

/// The overlap a contact can reach before the next build (see the header).
struct DeepestOverlap {
  double skin;
  double guard;  ///< fraction of the smaller radius
  double operator()(double overlap, double smaller_radius) const {
    return std::min(overlap + skin, guard * smaller_radius);
  }
};

void add_pair_conductance_bounds(const Particles& p, const NeighborList& list,
                                 const ContactTable& table, ConductanceModel model,
                                 DeepestOverlap deepest, std::vector<double>& sum) {
  list.for_each_candidate([&](std::uint32_t i, std::uint32_t j) {
    const double reach = p.radius[i] + p.radius[j];
    const double overlap =
        deepest(reach - norm(p.position[i] - p.position[j]), std::min(p.radius[i], p.radius[j]));
    const ContactCoefficients& c = table(p.material[i], p.material[j]);
    const double h = c.conductivity * pair_contact_length(model, p.radius[i], p.radius[j],
                                                          reach - overlap, c.overlap_scale);
    sum[i] += h;
    sum[j] += h;
  });
}

void add_wall_conductance_bounds(const Particles& p, const Wall& wall, const Vec3& offset,
                                 const std::vector<std::uint32_t>& candidates,
                                 const ContactTable& table, ConductanceModel model,
                                 DeepestOverlap deepest, std::vector<double>& sum) {
  visit_geometry(wall, [&](const auto& geometry) {
    for (const std::uint32_t i : candidates) {
      const double r = p.radius[i];
      WallTouches touches;
      geometry.touch(p.position[i] - offset, r + deepest.skin, touches);
      const ContactCoefficients& c = table(p.material[i], wall.material);
      for (int t = 0; t < touches.count; ++t) {
        const double overlap = deepest(r - touches.items[t].distance, r);
        sum[i] += c.conductivity * wall_contact_length(model, r, r - overlap, c.overlap_scale);
      }
    }
  });
}

}  // namespace

ConductionLimit conduction_limit(const Particles& p, const NeighborList& pairs,
                                 const ContactTable& table, ConductanceModel model, double guard,
                                 const std::vector<ConductingWall>& walls,
                                 const ParticleHeat& heat) {
  const DeepestOverlap deepest{pairs.skin(), guard};
  std::vector<double> sum(p.size(), 0.0);
  add_pair_conductance_bounds(p, pairs, table, model, deepest, sum);
  for (const ConductingWall& w : walls) {
    add_wall_conductance_bounds(p, *w.wall, w.offset, *w.candidates, table, model, deepest, sum);
  }
  ConductionLimit limit;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(sum[i] > 0.0)) continue;
    const double stable = p.mass[i] * heat.curve(p.material[i]).min_heat_capacity() / sum[i];
    if (stable < limit.time_step) {
      limit.time_step = stable;
      limit.critical = i;
    }
  }
  return limit;
}

}  // namespace dmls::engine
