#pragma once
// The contact network of a bed whose particles are at rest, for thermal-only stages.
//
// When mechanics are frozen the contacts do not change, so they are found once: for each
// particle the particles it touches, with the geometric length g of each contact (see
// conductance.hpp), and the fixed-temperature walls it touches. The list is full (both
// directions of every pair), so each particle sums its own heat flows in a fixed order and the
// result does not depend on the thread count.

#include <cstdint>
#include <vector>

#include "engine/contact/contact_coefficients.hpp"
#include "engine/particles.hpp"
#include "engine/thermal/conductance.hpp"
#include "engine/walls/wall.hpp"

namespace dmls::engine {

struct ThermalContacts {
  std::vector<std::uint32_t> first;       ///< size N + 1: contacts of i are first[i] .. first[i+1]
  std::vector<std::uint32_t> other;       ///< the touched particle
  std::vector<double> length;             ///< g of the contact, m
  std::vector<std::uint32_t> wall_first;  ///< size N + 1
  std::vector<std::uint32_t> wall;        ///< index of the touched wall
  std::vector<double> wall_length;        ///< g of the wall contact, m

  std::size_t pairs() const { return other.size() / 2; }
  std::size_t wall_contacts() const { return wall.size(); }
};

/// Finds the contacts of `particles` at time `time` (which places moving walls). Only walls with
/// a fixed temperature that are active at `time` are included: adiabatic walls exchange nothing.
ThermalContacts find_thermal_contacts(const Particles& particles, const ContactTable& table,
                                      const std::vector<Wall>& walls, double time,
                                      const ConductanceSettings& settings);

}  // namespace dmls::engine
