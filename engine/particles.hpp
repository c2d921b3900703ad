#pragma once
// The particles of a simulation, as a structure of arrays.
//
// Every per-particle quantity is its own contiguous array, so the kernels are plain loops over
// memory (and vectorise). Index i is a particle's current slot; `id` is its stable identity,
// which survives removal of other particles and spatial reordering. All values in SI units.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/vec3.hpp"

namespace dmls::engine {

/// One particle's initial state, for adding particles.
struct ParticleState {
  Vec3 position = {};
  Vec3 velocity = {};
  Vec3 angular_velocity = {};
  double radius = 0.0;
  double density = 0.0;
  std::int32_t material = 0;
  double temperature = 0.0;
};

/// Bits of Particles::thermal_state, set once and never cleared.
namespace thermal_state {
constexpr std::uint8_t kSintered = 1;  ///< reached the solidus
constexpr std::uint8_t kMolten = 2;    ///< reached the liquidus
constexpr std::uint8_t kBoiled = 4;    ///< exceeded the boiling point: the model is invalid there
}  // namespace thermal_state

struct Particles {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;  ///< moment of inertia of a solid sphere, 2/5 m r^2
  std::vector<std::int32_t> material;
  std::vector<double> temperature;
  std::vector<double> heat_flow;  ///< net heat flow into the particle, W
  /// Thermal history, kept through later stages: the highest temperature reached, the time spent
  /// at or above the sintering temperature, and ThermalState flags.
  std::vector<double> peak_temperature;
  std::vector<double> time_sintering;
  std::vector<std::uint8_t> thermal_state;
  std::vector<std::int64_t> id;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }

  /// Appends a particle; its id is one more than the largest id handed out or set so far.
  void add(const ParticleState& state);
  /// Gives the last-added particle the identity `identity` (a particle read back from a file);
  /// later additions continue above the largest identity seen.
  void set_last_id(std::int64_t identity);
  /// Keeps the particles for which keep[i] is true, in their order.
  void keep_only(const std::vector<bool>& keep);
  /// Reorders the particles: slot i receives the particle that was in slot order[i].
  void permute(const std::vector<std::size_t>& order);
  void reserve(std::size_t count);

 private:
  std::int64_t next_id_ = 1;
};

}  // namespace dmls::engine
