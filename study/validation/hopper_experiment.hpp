#pragma once
// The reference model's hopper experiment, shared by its two readings (hopper_case.cpp, a
// flat-bottomed bin; hopper_pyramid_case.cpp, the pyramid the experiment describes): 14,000
// glass beads (rho 2516 kg/m3, nu 0.22, e 0.62, mu 0.3) left a hopper 700 mm tall with 250 mm
// sides through a 57.5 mm square outlet in 29.3 s (the reference model's DEM: 29.4 s). Neither
// the bead diameter nor the hopper's shape below its sides was reported.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/material.hpp"
#include "validation/discharge_experiment.hpp"

namespace dmls::validation::hopper {

constexpr double kOutlet = 57.5e-3;           ///< m, the square outlet's side
constexpr double kExperimentTime = 29.3;      ///< s, 14,000 beads
constexpr double kReferenceModelTime = 29.4;  ///< s, the reference model's DEM
constexpr std::size_t kExperimentBeads = 14000;
constexpr double kDensity = 2516.0;  ///< kg/m3
constexpr double kTop = 0.25;        ///< m, the sides
constexpr double kHeight = 0.7;      ///< m

double bead_mass(double diameter);

/// The beads with the softened modulus `modulus`.
engine::Material beads(double modulus);

/// 15 % of the Rayleigh time of the softened beads.
double rayleigh_step(const engine::Material& material, double diameter);

/// Beverloo's flow through the square outlet from a flat bottom, kg/s: W = C rho_b sqrt(g)
/// (4/pi) (D0 - k d)^2.5 (the square's area over the circle's), C = 0.58, k = 1.5 and
/// rho_b = 0.6 rho.
double beverloo_rate(double diameter);

/// A discharge of `beads` beads of `diameter` at the softened `modulus`, poured with `seed`: the
/// gate at the outlet (z = 0), the time step, at most three times the experiment's time scaled
/// to the bead count, and a stop once nothing has left for a second. The case adds its
/// container, its fill region and its settling time.
DischargeSetup discharge_setup(double modulus, double diameter, std::size_t beads,
                               std::uint64_t seed);

/// The four vertical planes of a square bin of side `side` around the z axis.
std::vector<engine::Wall> square_sides(double side);

/// Until 95 % of the beads that leave have left: on a flat bottom the last few roll off the
/// heap one by one (no rolling resistance), a tail the experiment's stopwatch would not count.
double main_discharge_time(const DischargeResult& result);

/// One discharge per seed, and their means.
struct Pours {
  std::vector<double> rates, times;  ///< each pour's steady flow rate (kg/s), discharge time (s)
  double flow_rate = 0.0;            ///< their means
  double discharge_time = 0.0;
  double discharged_share = 0.0;
  double fill_height = 0.0;  ///< the highest pour's settled fill, m
  std::string flow_rates;    ///< each pour's, for the report
};
Pours pour(const std::vector<std::uint64_t>& seeds,
           const std::function<DischargeResult(std::uint64_t seed)>& discharge);

}  // namespace dmls::validation::hopper
