#include "contact_coefficients.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/contact_time_scales.hpp"

namespace dmls::engine {

double damping_ratio(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0)) {
    throw std::invalid_argument("restitution must lie in (0, 1]");
  }
  const double log_e = std::log(restitution);
  return log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
}

namespace {

double inverse_shear_term(double youngs, double poisson) {
  return 2.0 * (2.0 - poisson) * (1.0 + poisson) / youngs;
}

ContactCoefficients pair_coefficients(const Material& a, const Material& b,
                                      const ConductanceSettings& conductance,
                                      const ContactModelChoice& contact) {
  ContactCoefficients c;
  c.effective_modulus = effective_youngs_modulus(a.mechanics_youngs_modulus, a.poisson_ratio,
                                                 b.mechanics_youngs_modulus, b.poisson_ratio);
  c.effective_shear_modulus =
      1.0 / (inverse_shear_term(a.mechanics_youngs_modulus, a.poisson_ratio) +
             inverse_shear_term(b.mechanics_youngs_modulus, b.poisson_ratio));
  c.effective_true_modulus = effective_youngs_modulus(a.youngs_modulus, a.poisson_ratio,
                                                      b.youngs_modulus, b.poisson_ratio);
  c.tangential_damping_scale = std::sqrt(4.0 * c.effective_shear_modulus / c.effective_modulus);
  c.beta = damping_ratio(0.5 * (a.restitution + b.restitution));
  c.friction = 0.5 * (a.friction + b.friction);
  c.rolling_friction = 0.5 * (a.rolling_friction + b.rolling_friction);
  c.conductivity = mixed_conductivity(a.conductivity, b.conductivity);
  c.overlap_scale = overlap_scale(conductance, c.effective_modulus, c.effective_true_modulus);
  c.impact_speed = contact.impact_speed;
  return c;
}

}  // namespace

ContactTable::ContactTable(const std::vector<Material>& materials,
                           const ConductanceSettings& conductance,
                           const ContactModelChoice& contact)
    : count_(materials.size()) {
  if (materials.empty()) throw std::invalid_argument("a simulation needs at least one material");
  table_.resize(count_ * count_);
  for (std::size_t a = 0; a < count_; ++a) {
    for (std::size_t b = 0; b < count_; ++b) {
      table_[a * count_ + b] = pair_coefficients(materials[a], materials[b], conductance, contact);
    }
  }
}

bool ContactTable::has_rolling_friction() const {
  for (const ContactCoefficients& c : table_) {
    if (c.rolling_friction > 0.0) return true;
  }
  return false;
}

}  // namespace dmls::engine
