#pragma once
// Is a DEM time step small enough? The explicit integration of granular contacts is stable and
// accurate when the step is a small fraction of the Rayleigh time of the smallest, softest
// particle (common practice: 10-20 %) and resolves the shortest collision, whose duration the
// contact model gives.

#include <string>
#include <vector>

#include "engine/contact/contact_models.hpp"
#include "engine/material.hpp"

namespace dmls::engine {

struct TimeStepCheck {
  enum class Verdict { fine, warn, refuse };
  double rayleigh_time = 0.0;  ///< of the smallest, softest particle
  double collision_time =
      0.0;                ///< duration of a collision of two such particles at the impact speed
  double fraction = 0.0;  ///< time step / Rayleigh time
  Verdict verdict = Verdict::fine;
  std::string message;  ///< a sentence for the log
};

/// Above 20 % of the Rayleigh time: warn; above 100 %: refuse.
constexpr double kWarnRayleighFraction = 0.2;
constexpr double kRefuseRayleighFraction = 1.0;

/// Assesses `time_step` for particles of `min_radius` of the given materials colliding at
/// `contact.impact_speed` (> 0) under `contact`'s models.
TimeStepCheck check_time_step(double time_step, const std::vector<Material>& materials,
                              double min_radius, const ContactModelChoice& contact);

}  // namespace dmls::engine
