// Validation against the reference model's hopper experiment (hopper_experiment.hpp), read as a
// flat-bottomed square bin of 250 mm sides with the central 57.5 mm outlet, the bead diameter
// fitted: 12 mm is what Beverloo's law gives for the experiment's mean flow through this outlet
// (1.09 kg/s = 14,000 beads of 12 mm in 29.3 s). So the flow rate re-tests Beverloo's law (a
// check), not the experiment, and the discharge time meets the experiment's because the
// diameter was fitted to it (a comparison, said as such). The hopper's own shape, a pyramid, is
// hopper_pyramid_case.cpp's.
//
// A flat bottom keeps a heap at rest in the corners; the flow rate is the steady one (15 % to
// 60 % of the beads out) and the discharge time that until 95 % of the beads that leave have
// left. Neither may depend on the softened modulus: both are measured at two moduli, each as the
// mean of several pours (seeds), since one discharge's steady rate scatters by about 4 % from
// pour to pour at reduced size (five seeds: 1.12-1.24 kg/s at 5 MPa, and the same mean,
// 1.17 kg/s, at 20 and 50 MPa).
//
// Reduced size: 2,000 beads in a bin of 150 mm sides (still wider than 2.5 outlets, Beverloo's
// condition for the bin not to matter): the outlet, not the fill, sets the flow.

#include <fmt/format.h>

#include <limits>
#include <string>
#include <vector>

#include "validation/hopper_experiment.hpp"
#include "validation/mechanics_cases.hpp"

namespace dmls::validation {

namespace {

using namespace hopper;

constexpr double kBead = 12e-3;  ///< fitted by Beverloo's law to the experiment's mean flow

struct Bin {
  double side = kTop;
  std::size_t beads = kExperimentBeads;
};

/// The floor around the outlet: four plates at z = 0 framing a square hole.
std::vector<engine::Wall> floor_with_outlet(double side) {
  constexpr double kForever = std::numeric_limits<double>::infinity();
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

/// The bin: the floor and four side planes; the beads are poured loosely (solid fraction 0.25)
/// and settle behind the gate before it opens.
DischargeResult discharge(const Bin& g, double modulus, std::uint64_t seed) {
  DischargeSetup s = discharge_setup(modulus, kBead, g.beads, seed);
  s.container = floor_with_outlet(g.side);
  for (engine::Wall& side : square_sides(g.side)) s.container.push_back(std::move(side));
  const double solid = static_cast<double>(g.beads) * bead_mass(kBead) / kDensity;
  const double inner = g.side - kBead;
  const double column = solid / (0.25 * inner * inner);
  s.fill_low = {-0.5 * inner, -0.5 * inner, 0.5 * kBead};
  s.fill_high = {0.5 * inner, 0.5 * inner, column};
  // The highest beads fall about the column's height; then the bed comes to rest.
  s.settle_time = fall_time(column) + 0.5;
  return run_discharge(s);
}

}  // namespace

ValidationReport hopper_case(Size size) {
  ValidationReport report{"hopper", {}, 0.0};
  const bool full = size == Size::full;
  const Bin g = full ? Bin{} : Bin{0.15, 2000};
  const double soft = 5e6;
  const double stiffer = 20e6;
  // Four pours of 2,000 beads, or two of 14,000 (each of those holds 6,300 beads in its steady
  // window against 900), make the mean rate good to about 2 %.
  const std::vector<std::uint64_t> seeds =
      full ? std::vector<std::uint64_t>{3, 4} : std::vector<std::uint64_t>{3, 4, 5, 6};
  const Pours a = pour(seeds, [&](std::uint64_t seed) { return discharge(g, soft, seed); });
  const Pours b = pour(seeds, [&](std::uint64_t seed) { return discharge(g, stiffer, seed); });
  const std::string pours =
      fmt::format("mean of {} pours of {} beads of {:g} mm", seeds.size(), g.beads, kBead * 1e3);
  report.rows.push_back(relative_row(
      "steady flow rate, 5 MPa", a.flow_rate, beverloo_rate(kBead), 0.15, "kg/s",
      fmt::format("Beverloo's law at the fitted 12 mm (the experiment's mean rate: {:.3f} kg/s); "
                  "{} ({} kg/s); {:.0f} % discharged",
                  static_cast<double>(kExperimentBeads) * bead_mass(kBead) / kExperimentTime, pours,
                  a.flow_rates, 100.0 * a.discharged_share)));
  if (full) {
    report.rows.push_back(comparison_row(
        "discharge time, 5 MPa", a.times, kExperimentTime, 0.10 * kExperimentTime, "s", "",
        "experiment 29.3 s; the bead diameter was fitted to it, so agreeing is no prediction; "
        "until 95 % of what leaves has left"));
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
