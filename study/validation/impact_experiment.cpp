#include "impact_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "engine/contact/granular_model.hpp"
#include "engine/contact_time_scales.hpp"
#include "engine/dem_system.hpp"

namespace dmls::validation {

namespace {

using engine::Vec3;
constexpr double kForever = std::numeric_limits<double>::infinity();

/// The bodies of the impact, a small gap apart, approaching along z.
engine::Particles bodies(const ImpactSetup& s, double gap) {
  engine::Particles p;
  const Vec3 approach{s.tangential_speed, 0.0, -s.normal_speed};
  if (s.target == Target::sphere) {
    // Both spheres move, at half the speed each, so the centre of mass is at rest.
    p.add({{0, 0, s.radius + 0.5 * gap}, approach * 0.5, {}, s.radius, s.material.density, 0, 0});
    p.add({{0, 0, -s.radius - 0.5 * gap}, approach * -0.5, {}, s.radius, s.material.density, 0, 0});
  } else {
    p.add({{0, 0, s.radius + gap}, approach, {}, s.radius, s.material.density, 0, 0});
  }
  return p;
}

engine::DemSettings settings_for(const ImpactSetup& s, double model_time) {
  engine::DemSettings settings;
  settings.gravity = {};
  settings.time_step = model_time / s.steps_per_collision;
  settings.contact = s.contact;
  settings.skin = s.radius;
  settings.rebuilds_between_sorts = 0;  // keep body 0 in slot 0
  return settings;
}

}  // namespace

ImpactResult run_impact(const ImpactSetup& s) {
  if (!(s.normal_speed > 0.0)) throw std::invalid_argument("an impact needs a normal speed");
  const double mass = s.material.density * 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius, 3);
  const double modulus = engine::effective_youngs_modulus(
      s.material.mechanics_youngs_modulus, s.material.poisson_ratio,
      s.material.mechanics_youngs_modulus, s.material.poisson_ratio);
  const bool pair = s.target == Target::sphere;
  ImpactResult result;
  const double effective_radius = pair ? 0.5 * s.radius : s.radius;
  const double effective_mass = pair ? 0.5 * mass : mass;
  result.hertz_time =
      engine::hertz_contact_time(effective_radius, effective_mass, modulus, s.normal_speed);
  result.model_time =
      engine::collision_time(s.contact, engine::ContactTable({s.material}, {}, s.contact)(0, 0),
                             effective_radius, effective_mass, s.normal_speed);
  const engine::DemSettings settings = settings_for(s, result.model_time);
  const double gap = 2.0 * s.normal_speed * settings.time_step;
  std::vector<engine::Wall> walls;
  if (!pair) walls.push_back({engine::PlaneWall({0, 0, 0}, {0, 0, 1}), {}, kForever, 0});
  engine::DemSystem system(bodies(s, gap), {s.material}, std::move(walls), settings);
  // Run until the bodies touched and have separated again.
  bool touched = false;
  std::int64_t touching_steps = 0;
  for (std::int64_t step = 0; step < 100 * static_cast<std::int64_t>(s.steps_per_collision);
       ++step) {
    system.step();
    const engine::Particles& p = system.particles();
    const double overlap =
        pair ? 2.0 * s.radius - norm(p.position[0] - p.position[1]) : s.radius - p.position[0].z;
    result.max_overlap = std::max(result.max_overlap, overlap);
    const bool touching = system.contacts() + system.wall_contacts() > 0;
    touching_steps += touching ? 1 : 0;
    touched = touched || touching;
    if (touched && !touching) break;
  }
  const engine::Particles& p = system.particles();
  const Vec3 v = pair ? p.velocity[0] - p.velocity[1] : p.velocity[0];
  result.restitution = v.z / s.normal_speed;
  result.contact_time = static_cast<double>(touching_steps) * settings.time_step;
  result.tangential_after = p.velocity[0].x;
  result.spin_after = p.angular_velocity[0].y;
  return result;
}

}  // namespace dmls::validation
