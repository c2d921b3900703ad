#pragma once
// A single impact, measured: two spheres, or a sphere and a flat wall, meeting at a given speed
// and angle, integrated until they separate. The building block of the restitution,
// contact-duration and oblique-impact validations.

#include "engine/contact/contact_models.hpp"
#include "engine/material.hpp"

namespace dmls::validation {

enum class Target { sphere, wall };

struct ImpactSetup {
  Target target = Target::sphere;
  engine::Material material;
  double radius = 15e-6;
  double normal_speed = 0.5;           ///< approach speed along the normal, m/s
  double tangential_speed = 0.0;       ///< of the centre, along x (wall impacts)
  double steps_per_collision = 200.0;  ///< of the model's own duration (ImpactResult::model_time)
  engine::ContactModelChoice contact;  ///< Hertz unless set (a Hooke model needs impact_speed)
};

struct ImpactResult {
  double restitution = 0.0;   ///< normal separation speed / approach speed
  double contact_time = 0.0;  ///< s
  double hertz_time = 0.0;    ///< elastic Hertz duration at the approach speed, s
  /// The duration the contact model gives itself (engine::collision_time): Hertz's elastic one,
  /// or Hooke's damped half period; the time step is a fraction of it.
  double model_time = 0.0;
  double max_overlap = 0.0;       ///< deepest overlap during the impact, m
  double tangential_after = 0.0;  ///< centre velocity along x after the impact, m/s
  double spin_after = 0.0;        ///< angular velocity about y after the impact, rad/s
};

ImpactResult run_impact(const ImpactSetup& setup);

}  // namespace dmls::validation
