#include "energy_budget.hpp"

namespace dmls::engine {

EnergyBudget energy_budget(const Particles& p, const Vec3& gravity, const NeighborList& pairs,
                           const ContactTable& table, const ContactModel& model,
                           const std::vector<WallSpring>& walls) {
  EnergyBudget e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.translational += 0.5 * p.mass[i] * norm2(p.velocity[i]);
    e.rotational += 0.5 * p.inertia[i] * norm2(p.angular_velocity[i]);
    e.gravitational -= p.mass[i] * dot(gravity, p.position[i]);
  }
  std::visit(
      [&](const auto& composed) {
        using Model = std::decay_t<decltype(composed)>;
        for (std::size_t i = 0; i < p.size(); ++i) {
          for (std::uint32_t pair = pairs.first[i]; pair < pairs.first[i + 1]; ++pair) {
            const std::uint32_t j = pairs.partner[pair];
            const double overlap = p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j]);
            if (overlap <= 0.0) continue;
            e.elastic += Model::elastic_energy(
                table(p.material[i], p.material[j]), overlap,
                p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]),
                p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]), pairs.shear[pair]);
          }
        }
        for (const WallSpring& w : walls) {
          const std::uint32_t i = w.particle;
          e.elastic += Model::elastic_energy(table(p.material[i], w.wall_material), w.overlap,
                                             p.radius[i], p.mass[i], w.shear);
        }
      },
      model);
  return e;
}

}  // namespace dmls::engine
