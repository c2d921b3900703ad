// Validation against the reference model's hopper experiment: 14,000 glass beads (rho 2516 kg/m3,
// nu 0.22, e 0.62, mu 0.3) discharged from a hopper 700 mm tall with 250 mm sides and a 57.5 mm
// outlet in 29.3 s.
//
// The geometry is read as a flat-bottomed square bin, 250 x 250 mm and 700 mm tall, with a
// central square outlet of 57.5 mm: 14,000 beads of 12 mm fill it to 0.34 m. A pyramid frustum of
// those sizes was tried first: the beads do not fit in it, and its steep walls (8 degrees from the
// vertical) make a mass flow three times faster than the experiment's. The bead diameter was not
// reported; 12 mm is what Beverloo's law gives for the experiment's mean flow through this outlet
// (W = C rho_b sqrt(g) (D0 - k d)^2.5 (4/pi), the square's area over the circle's, with C = 0.58,
// k = 1.5 and rho_b = 0.6 rho: 1.09 kg/s = 14,000 beads of 12 mm in 29.3 s). A flat bottom keeps
// a heap at rest in the corners; the flow rate is the steady one (15 % to 60 % of the beads out)
// and the discharge time that until 95 % of the beads that leave have left. Neither may depend on
// the softened modulus: both are measured at two moduli, each as the mean of several pours
// (seeds), since one discharge's steady rate scatters by about 4 % from pour to pour at reduced
// size (five seeds: 1.12-1.24 kg/s at 5 MPa, and the same mean, 1.17 kg/s, at 20 and 50 MPa).
//
// Reduced size: 2,000 beads in a bin of 150 mm sides (still wider than 2.5 outlets, Beverloo's
// condition for the bin not to matter): the outlet, not the fill, sets the flow.

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "validation/case_materials.hpp"
#include "validation/discharge_experiment.hpp"
#include "validation/mechanics_cases.hpp"

namespace dmls::validation {

namespace {

constexpr double kBead = 12e-3;
constexpr double kOutlet = 57.5e-3;
constexpr double kExperimentTime = 29.3;  ///< s, 14,000 beads
constexpr std::size_t kExperimentBeads = 14000;
constexpr double kDensity = 2516.0;
constexpr double kForever = std::numeric_limits<double>::infinity();

struct HopperGeometry {
  double side = 0.25;
  std::size_t beads = kExperimentBeads;
};

double bead_mass() {
  return kDensity * std::numbers::pi / 6.0 * std::pow(kBead, 3);
}

/// Time step: 15 % of the Rayleigh time of the softened beads.
double rayleigh_step(const engine::Material& m) {
  const double shear = m.mechanics_youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  const double rayleigh = std::numbers::pi * 0.5 * kBead * std::sqrt(m.density / shear) /
                          (0.1631 * m.poisson_ratio + 0.8766);
  return 0.15 * rayleigh;
}

/// The floor around the outlet: four plates at z = 0 framing a square hole.
std::vector<engine::Wall> floor_with_outlet(double side) {
  const double h = 0.5 * side;
  const double o = 0.5 * kOutlet;
  const double strip = 0.5 * (h - o);  // half width of a plate beside the hole
  const engine::Vec3 x{1, 0, 0};
  const engine::Vec3 y{0, 1, 0};
  std::vector<engine::Wall> floor;
  for (const double sign : {-1.0, 1.0}) {
    floor.push_back(
        {engine::RectangleWall({sign * (o + strip), 0, 0}, x, y, strip, h), {}, kForever, 0});
    floor.push_back(
        {engine::RectangleWall({0, sign * (o + strip), 0}, x, y, o, strip), {}, kForever, 0});
  }
  return floor;
}

/// The bin: four side planes and the floor; the beads are poured loosely (solid fraction 0.25)
/// and settle behind the gate before it opens.
DischargeResult discharge(const HopperGeometry& g, double modulus, std::uint64_t seed) {
  DischargeSetup s;
  s.seed = seed;
  s.material = glass_beads(0.62, 0.3, 0.0, modulus);
  s.material.density = kDensity;
  s.diameter = kBead;
  s.beads = g.beads;
  const double half = 0.5 * g.side;
  s.container = floor_with_outlet(g.side);
  s.container.push_back({engine::PlaneWall({-half, 0, 0}, {1, 0, 0}), {}, kForever, 0});
  s.container.push_back({engine::PlaneWall({half, 0, 0}, {-1, 0, 0}), {}, kForever, 0});
  s.container.push_back({engine::PlaneWall({0, -half, 0}, {0, 1, 0}), {}, kForever, 0});
  s.container.push_back({engine::PlaneWall({0, half, 0}, {0, -1, 0}), {}, kForever, 0});
  const double solid = static_cast<double>(g.beads) * bead_mass() / kDensity;
  const double inner = g.side - kBead;
  const double column = solid / (0.25 * inner * inner);
  s.fill_low = {-0.5 * inner, -0.5 * inner, 0.5 * kBead};
  s.fill_high = {0.5 * inner, 0.5 * inner, column};
  s.outlet_height = 0.0;
  s.time_step = rayleigh_step(s.material);
  // The highest beads fall about the column's height; then the bed comes to rest.
  s.settle_time = fall_time(column) + 0.5;
  s.max_discharge_time =
      3.0 * kExperimentTime * static_cast<double>(g.beads) / static_cast<double>(kExperimentBeads);
  s.stall_time = 1.0;
  return run_discharge(s);
}

/// Until 95 % of the beads that leave have left: on a flat bottom the last few roll off the
/// heap one by one (no rolling resistance), a tail the experiment's stopwatch would not count.
double main_discharge_time(const DischargeResult& r) {
  if (r.times.empty()) return std::numeric_limits<double>::infinity();
  const auto count = static_cast<double>(r.times.size());
  return r.times[static_cast<std::size_t>(std::ceil(0.95 * count)) - 1];
}

/// Means over pours of one modulus.
struct PourMeans {
  double flow_rate = 0.0;
  double discharge_time = 0.0;
  double discharged_share = 0.0;
  std::string flow_rates;  ///< each pour's, for the report
};

PourMeans discharge_pours(const HopperGeometry& g, double modulus,
                          const std::vector<std::uint64_t>& seeds) {
  PourMeans m;
  const auto n = static_cast<double>(seeds.size());
  for (const std::uint64_t seed : seeds) {
    const DischargeResult r = discharge(g, modulus, seed);
    m.flow_rate += r.flow_rate / n;
    m.discharge_time += main_discharge_time(r) / n;
    m.discharged_share += r.discharged_mass / r.total_mass / n;
    m.flow_rates += fmt::format("{}{:.3f}", m.flow_rates.empty() ? "" : ", ", r.flow_rate);
  }
  return m;
}

}  // namespace

ValidationReport hopper_case(Size size) {
  ValidationReport report{"hopper", {}, 0.0};
  const bool full = size == Size::full;
  const HopperGeometry g = full ? HopperGeometry{} : HopperGeometry{0.15, 2000};
  const double experiment_rate =
      static_cast<double>(kExperimentBeads) * bead_mass() / kExperimentTime;
  const double soft = 5e6;
  const double stiffer = 20e6;
  // Four pours of 2,000 beads, or two of 14,000 (each of those holds 6,300 beads in its steady
  // window against 900), make the mean rate good to about 2 %.
  const std::vector<std::uint64_t> seeds =
      full ? std::vector<std::uint64_t>{3, 4} : std::vector<std::uint64_t>{3, 4, 5, 6};
  const PourMeans a = discharge_pours(g, soft, seeds);
  const PourMeans b = discharge_pours(g, stiffer, seeds);
  const std::string pours =
      fmt::format("mean of {} pours of {} beads of {:g} mm", seeds.size(), g.beads, kBead * 1e3);
  report.rows.push_back(
      relative_row("steady flow rate, 5 MPa", a.flow_rate, experiment_rate, 0.15, "kg/s",
                   fmt::format("experiment: {} beads in {} s; {} ({} kg/s); {:.0f} % discharged",
                               kExperimentBeads, kExperimentTime, pours, a.flow_rates,
                               100.0 * a.discharged_share)));
  if (full) {
    report.rows.push_back(relative_row("discharge time, 5 MPa", a.discharge_time, kExperimentTime,
                                       0.15, "s",
                                       "experiment 29.3 s; until 95 % of what leaves has left"));
  }
  // The ratio of two means of four reduced pours scatters by about 2.7 % (3.8 % per pour): the
  // reduced check allows three times that, 8 %; the full one 5 %.
  report.rows.push_back(relative_row(
      "steady flow rate 20 MPa / 5 MPa", b.flow_rate / a.flow_rate, 1.0, full ? 0.05 : 0.08, "1",
      fmt::format("the softened modulus must not matter; 20 MPa: {} kg/s", b.flow_rates)));
  if (full) {
    report.rows.push_back(relative_row(
        "discharge time 20 MPa / 5 MPa", b.discharge_time / a.discharge_time, 1.0, 0.05, "1",
        fmt::format("{:.2f} s at 20 MPa; steady rate {:.3f} kg/s", b.discharge_time, b.flow_rate)));
  }
  return report;
}

}  // namespace dmls::validation
