#include "particles.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace dmls::engine {

namespace {

template <typename T>
void keep_entries(std::vector<T>& values, const std::vector<bool>& keep) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (keep[i]) values[kept++] = values[i];
  }
  values.resize(kept);
}

template <typename T>
void permute_entries(std::vector<T>& values, const std::vector<std::size_t>& order) {
  std::vector<T> reordered(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) reordered[i] = values[order[i]];
  values.swap(reordered);
}

template <typename Visitor>
void for_each_array(Particles& p, Visitor&& visit) {
  visit(p.position);
  visit(p.velocity);
  visit(p.angular_velocity);
  visit(p.force);
  visit(p.torque);
  visit(p.radius);
  visit(p.mass);
  visit(p.inertia);
  visit(p.material);
  visit(p.temperature);
  visit(p.heat_flow);
  visit(p.peak_temperature);
  visit(p.time_sintering);
  visit(p.thermal_state);
  visit(p.id);
}

}  // namespace

void Particles::add(const ParticleState& state) {
  if (!(state.radius > 0.0) || !(state.density > 0.0)) {
    throw std::invalid_argument("a particle needs a positive radius and density");
  }
  const double mass_value =
      state.density * 4.0 / 3.0 * std::numbers::pi * state.radius * state.radius * state.radius;
  position.push_back(state.position);
  velocity.push_back(state.velocity);
  angular_velocity.push_back(state.angular_velocity);
  force.push_back({});
  torque.push_back({});
  radius.push_back(state.radius);
  mass.push_back(mass_value);
  inertia.push_back(0.4 * mass_value * state.radius * state.radius);
  material.push_back(state.material);
  temperature.push_back(state.temperature);
  heat_flow.push_back(0.0);
  peak_temperature.push_back(state.temperature);
  time_sintering.push_back(0.0);
  thermal_state.push_back(0);
  id.push_back(next_id_++);
}

void Particles::set_last_id(std::int64_t identity) {
  if (id.empty()) throw std::logic_error("set_last_id on empty particles");
  id.back() = identity;
  next_id_ = std::max(next_id_, identity + 1);
}

void Particles::keep_only(const std::vector<bool>& keep) {
  if (keep.size() != size()) throw std::invalid_argument("keep mask has the wrong size");
  for_each_array(*this, [&](auto& values) { keep_entries(values, keep); });
}

void Particles::permute(const std::vector<std::size_t>& order) {
  if (order.size() != size()) throw std::invalid_argument("permutation has the wrong size");
  for_each_array(*this, [&](auto& values) { permute_entries(values, order); });
}

void Particles::reserve(std::size_t count) {
  for_each_array(*this, [&](auto& values) { values.reserve(count); });
}

}  // namespace dmls::engine
