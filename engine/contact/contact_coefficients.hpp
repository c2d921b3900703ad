#pragma once
// The contact coefficients of every pair of materials, computed once per simulation.
//
// Particles and walls carry a material index; a contact between materials a and b reads its
// effective moduli, damping ratio and friction from this table instead of mixing properties in
// the hot loop. Effective moduli follow Hertz-Mindlin (1/Y* = sum (1 - nu^2)/Y,
// 1/G* = sum 2 (2 - nu)(1 + nu)/Y); restitution and friction of unlike materials are the means of
// the two materials' values (LIGGGHTS asks the user for the full matrix; a mean is the neutral
// default and equals the value itself for like materials). The table also holds what a contact
// needs to conduct heat (conductance.hpp): the mixed conductivity of the two materials' constant
// conductivities and the area correction's overlap scale, for the settings it was made with.
// What a contact model reads of its settings (the impact speed of a Hooke model) is copied in too,
// so a kernel needs nothing beyond its pair's coefficients.

#include <cstdint>
#include <vector>

#include "engine/contact/contact_models.hpp"
#include "engine/material.hpp"
#include "engine/thermal/conductance.hpp"

namespace dmls::engine {

struct ContactCoefficients {
  double effective_modulus = 0.0;        ///< Y* of the mechanics moduli
  double effective_shear_modulus = 0.0;  ///< G*
  double effective_true_modulus = 0.0;   ///< Y* of the true moduli (thermal contact area)
  double beta = 0.0;                     ///< ln e / sqrt(ln^2 e + pi^2), <= 0
  /// sqrt(S_t / S_n) = sqrt(8 G* / (2 Y*)): tangential over normal Hertz damping coefficient.
  double tangential_damping_scale = 0.0;
  double friction = 0.0;
  double rolling_friction = 0.0;
  double impact_speed =
      0.0;  ///< m/s, Hooke's stiffness is matched to Hertz's at (ContactModelChoice)
  double conductivity = 0.0;   ///< mixed_conductivity of the constant conductivities, W/(m K)
  double overlap_scale = 1.0;  ///< true / mechanics overlap, overlap_scale of the settings
};

/// beta = ln e / sqrt(ln^2 e + pi^2): the damping ratio that gives restitution e.
double damping_ratio(double restitution);

class ContactTable {
 public:
  explicit ContactTable(const std::vector<Material>& materials,
                        const ConductanceSettings& conductance = {},
                        const ContactModelChoice& contact = {});

  const ContactCoefficients& operator()(std::int32_t a, std::int32_t b) const {
    return table_[static_cast<std::size_t>(a) * count_ + static_cast<std::size_t>(b)];
  }
  std::size_t materials() const { return count_; }
  bool has_rolling_friction() const;

 private:
  std::size_t count_ = 0;
  std::vector<ContactCoefficients> table_;
};

}  // namespace dmls::engine
