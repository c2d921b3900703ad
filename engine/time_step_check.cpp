#include "time_step_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "engine/contact/granular_model.hpp"
#include "engine/contact_time_scales.hpp"

namespace dmls::engine {

TimeStepCheck check_time_step(double time_step, const std::vector<Material>& materials,
                              double min_radius, const ContactModelChoice& contact) {
  const double impact_speed = contact.impact_speed;
  if (materials.empty() || !(min_radius > 0.0) || !(impact_speed > 0.0) || !(time_step > 0.0)) {
    throw std::invalid_argument("check_time_step needs materials, a radius, a speed and a step");
  }
  TimeStepCheck check;
  check.rayleigh_time = std::numeric_limits<double>::infinity();
  check.collision_time = std::numeric_limits<double>::infinity();
  const ContactTable table(materials, {}, contact);
  for (std::size_t k = 0; k < materials.size(); ++k) {
    const Material& m = materials[k];
    check.rayleigh_time = std::min(
        check.rayleigh_time,
        rayleigh_time(min_radius, m.density, m.mechanics_shear_modulus(), m.poisson_ratio));
    const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * std::pow(min_radius, 3);
    const auto material = static_cast<std::int32_t>(k);
    check.collision_time =
        std::min(check.collision_time, collision_time(contact, table(material, material),
                                                      0.5 * min_radius, 0.5 * mass, impact_speed));
  }
  check.fraction = time_step / check.rayleigh_time;
  const std::string numbers = fmt::format(
      "time step {:.3g} s is {:.1f} % of the Rayleigh time {:.3g} s; a collision at "
      "{:.3g} m/s lasts {:.3g} s ({:.0f} steps)",
      time_step, 100.0 * check.fraction, check.rayleigh_time, impact_speed, check.collision_time,
      check.collision_time / time_step);
  if (check.fraction > kRefuseRayleighFraction) {
    check.verdict = TimeStepCheck::Verdict::refuse;
    check.message = numbers + "; the integration would be unstable";
  } else if (check.fraction > kWarnRayleighFraction) {
    check.verdict = TimeStepCheck::Verdict::warn;
    check.message = numbers + "; above 20 % the contacts are poorly resolved";
  } else {
    check.message = numbers;
  }
  return check;
}

}  // namespace dmls::engine
