#pragma once
// A granular contact model composed of sub-models, as in LAMMPS' pair_style granular:
// a normal model (stiffness), a damping model, a tangential model (with history) and a rolling
// model. GranularModel<...> puts them together at compile time, so a kernel instantiated for one
// model has no dispatch inside its loop; ContactModel (a variant) is resolved once per kernel.
// Adding a sub-model means adding one small struct here and one alternative to the variant.
//
// Formulas are those LIGGGHTS documents for `model hertz tangential history`:
//   k_n = 4/3 Y* sqrt(R* d),  S_n = 2 Y* sqrt(R* d),  gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*)
//   k_t = 8 G* sqrt(R* d),    S_t = 8 G* sqrt(R* d),  gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*)
//   F_n = k_n d - gamma_n v_n, F_t = -(k_t s + gamma_t v_t), |F_t| <= mu |F_n|
// where d is the overlap and s the shear displacement carried from step to step.
//
// The pair kernel evaluates several contacts at once in vector registers, which needs bodies
// without branches (results are selected, not branched to), sub-models inlined (always_inline:
// the loop is too large for GCC's heuristics) and Vec3 locals that are not `const` (GCC 12 keeps a
// const aggregate filled through a return slot in memory, and an aggregate copy stops the
// vectoriser).

#include <cmath>
#include <variant>

#include "engine/contact/contact_coefficients.hpp"
#include "engine/vec3.hpp"

namespace dmls::engine {

/// The kinematics of one contact, from the point of view of particle i.
struct ContactKinematics {
  Vec3 normal;           ///< unit vector from the partner towards particle i
  double overlap = 0.0;  ///< > 0
  double effective_radius = 0.0;
  double effective_mass = 0.0;
  Vec3 relative_velocity;  ///< v_i - v_j of the centres
  Vec3 spin_sum;           ///< r_i w_i + r_j w_j (gives the contact-point velocity)
  Vec3 relative_spin;      ///< w_i - w_j (rolling resistance)
};

struct ContactForce {
  Vec3 force;           ///< on particle i (the partner receives -force)
  Vec3 tangential;      ///< tangential part of `force`; makes the torques
  Vec3 rolling_torque;  ///< on particle i (the partner receives -rolling_torque)
};

/// Hertz normal stiffness and its damping "stiffness" S_n.
struct HertzNormal {
  struct Stiffness {
    double k = 0.0;
    double s = 0.0;
    double contact_root = 0.0;  ///< sqrt(R* d)
  };
  [[gnu::always_inline]] static Stiffness stiffness(const ContactCoefficients& c, double overlap,
                                                    double radius) {
    const double root = std::sqrt(radius * overlap);
    return {4.0 / 3.0 * c.effective_modulus * root, 2.0 * c.effective_modulus * root, root};
  }
};

/// Damping -2 sqrt(5/6) beta sqrt(S m*): gives restitution e for Hertz contacts.
/// The tangential coefficient is the normal one times sqrt(S_t / S_n), a constant of the material
/// pair (ContactCoefficients::tangential_damping_scale), which spares a square root per contact.
struct HertzDamping {
  [[gnu::always_inline]] static double coefficient(const ContactCoefficients& c, double s,
                                                   double mass) {
    return -2.0 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(s * mass);
  }
  [[gnu::always_inline]] static double tangential(const ContactCoefficients& c,
                                                  double normal_coefficient) {
    return normal_coefficient * c.tangential_damping_scale;
  }
};

/// Mindlin tangential spring with history, viscous damping and a Coulomb limit:
/// F_t = -(k_t s + gamma_t v_t), and where that exceeds mu |F_n| the contact slides: F_t is
/// scaled back onto the cone and the spring is set to carry it, s = -F_t / k_t. Setting the
/// spring from the force alone (LAMMPS also adds gamma_t v_t / k_t) keeps the next step's trial
/// force opposed to the slip even while k_t grows quickly at the start of a collision; with the
/// damping folded into the spring, a strongly damped contact can flip the force onto the slip.
/// S_t = k_t for Mindlin, so the damping is Damping's tangential counterpart of the normal one.
template <class Damping>
struct MindlinHistoryTangential {
  [[gnu::always_inline]] static Vec3 force(const ContactCoefficients& c, double contact_root,
                                           double normal_damping, const Vec3& slip_velocity,
                                           const Vec3& normal, double normal_force, double dt,
                                           Vec3& shear) {
    const double k = 8.0 * c.effective_shear_modulus * contact_root;
    const double gamma = Damping::tangential(c, normal_damping);
    shear += slip_velocity * dt;
    shear -= normal * dot(shear, normal);  // keep the spring in the current tangent plane
    Vec3 trial = -(shear * k + slip_velocity * gamma);
    const double limit = c.friction * std::abs(normal_force);
    const double magnitude_squared = norm2(trial);
    const bool slides = magnitude_squared > limit * limit;
    // One division for both the rescaling onto the cone and the spring that carries it. It is
    // made whether or not the contact slides, and the results are selected: a branch-free body
    // lets the pair kernel evaluate several contacts at once in vector registers.
    const double shrink = limit / (std::sqrt(magnitude_squared) * k);
    shear = select(slides, trial * (-shrink), shear);
    return select(slides, trial * (shrink * k), trial);
  }
};

struct NoRolling {
  static constexpr bool enabled = false;
  [[gnu::always_inline]] static Vec3 torque(const ContactCoefficients&, double, double,
                                            const Vec3&) {
    return {};
  }
};

/// Constant directional torque (LIGGGHTS `rolling_friction cdt`): -mu_r |F_n,elastic| R* w/|w|.
struct ConstantTorqueRolling {
  static constexpr bool enabled = true;
  [[gnu::always_inline]] static Vec3 torque(const ContactCoefficients& c,
                                            double elastic_normal_force, double radius,
                                            const Vec3& relative_spin) {
    const double spin = norm(relative_spin);
    const double scale = -c.rolling_friction * elastic_normal_force * radius / spin;
    return select(spin == 0.0, Vec3{}, relative_spin * scale);
  }
};

template <class Normal, class Damping, class Tangential, class Rolling>
struct GranularModel {
  static constexpr bool has_rolling = Rolling::enabled;

  /// The force of one contact; updates its shear history. Always inlined: it is the body of the
  /// contact loops, and a call per contact would cost a fifth of a step.
  [[gnu::always_inline]] static ContactForce evaluate(const ContactCoefficients& c,
                                                      const ContactKinematics& q, double dt,
                                                      Vec3& shear) {
    const auto stiffness = Normal::stiffness(c, q.overlap, q.effective_radius);
    const double gamma_n = Damping::coefficient(c, stiffness.s, q.effective_mass);
    const double approach = dot(q.relative_velocity, q.normal);
    const double elastic = stiffness.k * q.overlap;
    const double normal_force = elastic - gamma_n * approach;
    Vec3 tangential_velocity = q.relative_velocity - q.normal * approach;
    Vec3 slip = tangential_velocity + cross(q.normal, q.spin_sum);
    Vec3 tangential = Tangential::force(c, stiffness.contact_root, gamma_n, slip, q.normal,
                                        normal_force, dt, shear);
    return {q.normal * normal_force + tangential, tangential,
            Rolling::torque(c, elastic, q.effective_radius, q.relative_spin)};
  }
};

using HertzMindlin =
    GranularModel<HertzNormal, HertzDamping, MindlinHistoryTangential<HertzDamping>, NoRolling>;
using HertzMindlinRolling =
    GranularModel<HertzNormal, HertzDamping, MindlinHistoryTangential<HertzDamping>,
                  ConstantTorqueRolling>;

/// The models a simulation can run; chosen once, dispatched once per kernel.
using ContactModel = std::variant<HertzMindlin, HertzMindlinRolling>;

}  // namespace dmls::engine
