#pragma once
// The contact sub-models by name: the registry the input's `[contact]` keys choose from.
//
// Every sub-model family (normal, damping, tangential, rolling) lists its models here once, with
// the name the input uses and a one-line summary; the input schema takes its choices from these
// lists and the input reference prints them, so a model added here is offered everywhere. The
// choice travels to the engine as a ContactModelChoice (plain values, no strings); which
// compiled composition runs it is decided once per simulation (compose_contact_model,
// granular_model.hpp), never per contact.

#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dmls::engine {

enum class NormalModelKind { hertz, hooke };
enum class DampingModelKind { restitution };
enum class TangentialModelKind { history };
enum class RollingModelKind { none, constant_torque };

/// The sub-models of a simulation's contacts, and the impact speed Hooke's stiffness is matched
/// to Hertz's at (needed by `hooke` only; the time-step check also collides particles at it).
struct ContactModelChoice {
  NormalModelKind normal = NormalModelKind::hertz;
  DampingModelKind damping = DampingModelKind::restitution;
  TangentialModelKind tangential = TangentialModelKind::history;
  /// constant_torque acts where a material pair has rolling friction; none turns it off.
  RollingModelKind rolling = RollingModelKind::constant_torque;
  double impact_speed = std::numeric_limits<double>::quiet_NaN();  ///< m/s
};

/// One model of a family: its kind, its name in the input and what it is.
template <class Kind>
struct SubModelEntry {
  Kind kind;
  std::string_view name;
  std::string_view summary;
};

inline constexpr std::array kNormalModels{
    SubModelEntry<NormalModelKind>{
        NormalModelKind::hertz, "hertz",
        "Hertz's spring, k_n = 4/3 Y* sqrt(R* d), as LIGGGHTS' model hertz"},
    SubModelEntry<NormalModelKind>{
        NormalModelKind::hooke, "hooke",
        "a linear spring with Hertz's peak overlap at contact.impact_speed, as LIGGGHTS' "
        "model hooke"},
};
inline constexpr std::array kDampingModels{
    SubModelEntry<DampingModelKind>{
        DampingModelKind::restitution, "restitution",
        "viscous, giving material.restitution with the normal model's stiffness"},
};
inline constexpr std::array kTangentialModels{
    SubModelEntry<TangentialModelKind>{
        TangentialModelKind::history, "history",
        "a Coulomb-limited spring with history and the normal model's k_t, as LIGGGHTS' "
        "tangential history"},
};
inline constexpr std::array kRollingModels{
    SubModelEntry<RollingModelKind>{
        RollingModelKind::constant_torque, "constant-torque",
        "a torque mu_r F_n R* against the relative spin, as LIGGGHTS' rolling_friction cdt"},
    SubModelEntry<RollingModelKind>{
        RollingModelKind::none, "none",
        "no rolling resistance, whatever material.rolling_friction says"},
};

/// The names of a family, in the registry's order (the schema's choices).
template <class Kind, std::size_t N>
std::vector<std::string> sub_model_names(const std::array<SubModelEntry<Kind>, N>& family) {
  std::vector<std::string> names;
  for (const SubModelEntry<Kind>& entry : family) names.emplace_back(entry.name);
  return names;
}

/// The model of `family` called `name`; std::invalid_argument for a name it does not have.
template <class Kind, std::size_t N>
Kind sub_model(const std::array<SubModelEntry<Kind>, N>& family, std::string_view name) {
  for (const SubModelEntry<Kind>& entry : family) {
    if (entry.name == name) return entry.kind;
  }
  throw std::invalid_argument("no contact sub-model is called '" + std::string(name) + "'");
}

/// The name of `kind` in `family`.
template <class Kind, std::size_t N>
std::string_view sub_model_name(const std::array<SubModelEntry<Kind>, N>& family, Kind kind) {
  for (const SubModelEntry<Kind>& entry : family) {
    if (entry.kind == kind) return entry.name;
  }
  throw std::invalid_argument("a contact sub-model missing from its registry");
}

}  // namespace dmls::engine
