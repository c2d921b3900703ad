#include "thermal_contacts.hpp"

#include <algorithm>

#include "engine/cell_grid.hpp"
#include "engine/parallel.hpp"

namespace dmls::engine {

namespace {

template <class Emit>
void visit_touching(const Particles& p, const CellGrid& grid, const ContactTable& table,
                    const ConductanceSettings& s, std::size_t i, Emit&& emit) {
  const Vec3 xi = p.position[i];
  grid.for_each_near(grid.cell_of(xi), [&](std::uint32_t j) {
    if (j == i) return;
    const double reach = p.radius[i] + p.radius[j];
    const double d2 = norm2(xi - p.position[j]);
    if (d2 >= reach * reach) return;
    const ContactCoefficients& c = table(p.material[i], p.material[j]);
    const double scale = overlap_scale(s, c.effective_modulus, c.effective_true_modulus);
    const double g = pair_contact_length(s.model, p.radius[i], p.radius[j], std::sqrt(d2), scale);
    if (g > 0.0) emit(j, g);
  });
}

/// Two passes (count, then fill) so that every particle writes only its own range.
void find_pairs(const Particles& p, const ContactTable& table, const ConductanceSettings& s,
                ThermalContacts& out) {
  const std::size_t n = p.size();
  out.first.assign(n + 1, 0);
  if (n == 0) return;
  const double max_radius = *std::max_element(p.radius.begin(), p.radius.end());
  const CellGrid grid(p.position, 2.0 * max_radius);
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
  for (std::int64_t i = 0; i < count; ++i) {
    std::uint32_t touching = 0;
    visit_touching(p, grid, table, s, static_cast<std::size_t>(i),
                   [&](std::uint32_t, double) { ++touching; });
    out.first[static_cast<std::size_t>(i) + 1] = touching;
  }
  for (std::size_t i = 0; i < n; ++i) out.first[i + 1] += out.first[i];
  out.other.resize(out.first[n]);
  out.length.resize(out.first[n]);
#pragma omp parallel for schedule(static) if (count >= kMinParallelLoop)
  for (std::int64_t i = 0; i < count; ++i) {
    std::uint32_t slot = out.first[static_cast<std::size_t>(i)];
    visit_touching(p, grid, table, s, static_cast<std::size_t>(i), [&](std::uint32_t j, double g) {
      out.other[slot] = j;
      out.length[slot++] = g;
    });
  }
}

void find_wall_contacts(const Particles& p, const ContactTable& table,
                        const std::vector<Wall>& walls, double time, const ConductanceSettings& s,
                        ThermalContacts& out) {
  const std::size_t n = p.size();
  std::vector<std::vector<std::pair<std::uint32_t, double>>> touched(n);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    if (!wall.temperature || !wall.active(time)) continue;
    const Vec3 offset = wall.translation(time);
    visit_geometry(wall, [&](const auto& geometry) {
      for (std::size_t i = 0; i < n; ++i) {
        WallTouches touches;
        geometry.touch(p.position[i] - offset, p.radius[i], touches);
        const ContactCoefficients& c = table(p.material[i], wall.material);
        const double scale = overlap_scale(s, c.effective_modulus, c.effective_true_modulus);
        for (int t = 0; t < touches.count; ++t) {
          const double g =
              wall_contact_length(s.model, p.radius[i], touches.items[t].distance, scale);
          if (g > 0.0) touched[i].push_back({static_cast<std::uint32_t>(w), g});
        }
      }
    });
  }
  out.wall_first.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    out.wall_first[i + 1] = out.wall_first[i] + static_cast<std::uint32_t>(touched[i].size());
    for (const auto& [w, g] : touched[i]) {
      out.wall.push_back(w);
      out.wall_length.push_back(g);
    }
  }
}

}  // namespace

ThermalContacts find_thermal_contacts(const Particles& particles, const ContactTable& table,
                                      const std::vector<Wall>& walls, double time,
                                      const ConductanceSettings& settings) {
  ThermalContacts contacts;
  find_pairs(particles, table, settings, contacts);
  find_wall_contacts(particles, table, walls, time, settings, contacts);
  return contacts;
}

}  // namespace dmls::engine
