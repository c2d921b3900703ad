#include "particle_heat.hpp"

#include <cmath>

#include "engine/parallel.hpp"

namespace dmls::engine {

ParticleHeat::ParticleHeat(const std::vector<Material>& materials, double sintering_temperature) {
  for (const Material& m : materials) {
    curves_.emplace_back(m);
    const double sintering = sintering_threshold(m, sintering_temperature);
    thresholds_.push_back(
        {sintering, m.solidus, m.liquidus, m.boiling_point, curves_.back().constant_capacity()});
  }
}

double ParticleHeat::enthalpy(const Particles& p) const {
  std::vector<double> h(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) h[i] = enthalpy(p, i);
  return deterministic_sum(h);
}

}  // namespace dmls::engine
