#pragma once
// Discharge of beads from a container through an outlet: fill, settle behind a gate, open the
// gate, record the discharged mass over time. The building block of the Beverloo and hopper
// validations.

#include <cmath>
#include <limits>
#include <vector>

#include "engine/material.hpp"
#include "engine/walls/wall.hpp"

namespace dmls::validation {

/// m/s^2, as the engine's default gravity (DemSettings).
constexpr double kDischargeGravity = 9.81;

/// s for a bead to fall `height` from rest: the settling of a loose pour starts with it.
inline double fall_time(double height) {
  return std::sqrt(2.0 * height / kDischargeGravity);
}

struct DischargeSetup {
  engine::Material material;
  double diameter = 2e-3;
  std::size_t beads = 2000;
  std::vector<engine::Wall> container;  ///< walls that hold the beads (outlet open)
  engine::Vec3 fill_low, fill_high;     ///< region the beads are poured into
  /// Height of the outlet: a horizontal gate closes it until the beads have settled, and beads
  /// two diameters below it have left.
  double outlet_height = 0.0;
  double time_step = 1e-5;
  double settle_time = 0.3;          ///< s
  double max_discharge_time = 10.0;  ///< s after opening
  std::size_t stop_percent = 99;     ///< stop once this share of the beads has left
  /// The steady flow rate is measured while this share of the beads leaves, in per cent.
  std::size_t steady_from_percent = 15, steady_to_percent = 60;
  /// Stop once no bead has left for this long (s): a flat-bottomed bin keeps a heap at rest.
  double stall_time = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 3;
};

struct DischargeResult {
  double total_mass = 0.0;       ///< kg poured
  double fill_height = 0.0;      ///< top of the settled fill (98th percentile of the beads), m
  double flow_rate = 0.0;        ///< kg/s, steady part (DischargeSetup::steady_*_percent)
  double discharge_time = 0.0;   ///< s from opening until 99 % of the mass has left (inf if not)
  double flow_end = 0.0;         ///< s from opening until the last bead left
  double discharged_mass = 0.0;  ///< kg
  std::vector<double> times;     ///< departure times after opening, s
};

DischargeResult run_discharge(const DischargeSetup& setup);

}  // namespace dmls::validation
