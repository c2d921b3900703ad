// Validation against the reference model's hopper experiment (hopper_experiment.hpp) in the
// hopper's own shape as reported: a square pyramid frustum (a triangle mesh wall) from 250 mm
// sides at the top to the 57.5 mm outlet over 700 mm, its walls 7.8 degrees from the vertical.
// Nothing is fitted to the experiment: the bead diameter, 11 mm, is the largest whole millimetre
// whose 14,000 beads fit in the frustum at a loose packing (11.5 mm at a solid fraction of 0.6;
// 12 mm do not fit). The beads are poured into a chute of the top's size above the frustum and
// settle behind a gate at the outlet before it opens.
//
// Checks: the beads fit, and walls this steep make a mass flow faster than Beverloo's funnel flow
// from a flat bottom through the same outlet (Rose and Tanaka's hopper factor exceeds 1).
// Comparisons: the steady flow rate against the mean rate of 14,000 such beads leaving in the
// experiment's 29.3 s, and at full size the discharge time against 29.3 s (the reference model:
// 29.4 s). Reduced size: 2,000 beads in a frustum of 150 mm top with the full one's wall angle
// (336 mm tall), one pour.

#include <fmt/format.h>

#include <limits>
#include <string>
#include <vector>

#include "engine/walls/pyramid_hopper.hpp"
#include "validation/hopper_experiment.hpp"
#include "validation/mechanics_cases.hpp"

namespace dmls::validation {

namespace {

using namespace hopper;

constexpr double kBead = 11e-3;  ///< the largest whole millimetre that fits
constexpr double kModulus = 5e6;

struct Frustum {
  double top = kTop;
  double height = kHeight;
  std::size_t beads = kExperimentBeads;
};

/// The frustum as a mesh, with the four vertical planes on its top edges as the chute the beads
/// are poured through (inside the frustum every bead is farther in than the planes).
DischargeResult discharge(const Frustum& g, std::uint64_t seed) {
  constexpr double kForever = std::numeric_limits<double>::infinity();
  DischargeSetup s = discharge_setup(kModulus, kBead, g.beads, seed);
  s.container.push_back(
      {engine::make_pyramid_hopper(g.top, kOutlet, g.height, {0, 0, 0}), {}, kForever, 0});
  for (engine::Wall& side : square_sides(g.top)) s.container.push_back(std::move(side));
  // Poured at a solid fraction of 0.3 into the chute right above the frustum.
  const double solid = static_cast<double>(g.beads) * bead_mass(kBead) / kDensity;
  const double inner = g.top - kBead;
  const double column = solid / (0.3 * inner * inner);
  s.fill_low = {-0.5 * inner, -0.5 * inner, g.height};
  s.fill_high = {0.5 * inner, 0.5 * inner, g.height + column};
  s.settle_time = fall_time(g.height + column) + 0.5;
  return run_discharge(s);
}

}  // namespace

ValidationReport hopper_pyramid_case(Size size) {
  ValidationReport report{"hopper-pyramid", {}, 0.0};
  const bool full = size == Size::full;
  const double slope = 0.5 * (kTop - kOutlet) / kHeight;  // of a side, from the vertical
  const Frustum g = full ? Frustum{} : Frustum{0.15, 0.5 * (0.15 - kOutlet) / slope, 2000};
  const std::vector<std::uint64_t> seeds =
      full ? std::vector<std::uint64_t>{3, 4} : std::vector<std::uint64_t>{3};
  const Pours p = pour(seeds, [&](std::uint64_t seed) { return discharge(g, seed); });
  const std::string pours = fmt::format(
      "{} pour(s) of {} beads of {:g} mm, {:.0f} mm to {:.1f} mm over {:.0f} mm "
      "({} kg/s)",
      seeds.size(), g.beads, kBead * 1e3, g.top * 1e3, kOutlet * 1e3, g.height * 1e3, p.flow_rates);
  ValidationRow fits =
      interval_row("fill height", p.fill_height, 0.0, g.height, "m",
                   fmt::format("the settled beads fit in the frustum; {:.0f} % discharged",
                               100.0 * p.discharged_share));
  fits.reference_text = fmt::format("< {:g}", g.height);
  report.rows.push_back(fits);
  ValidationRow mass_flow =
      interval_row("steady flow rate / Beverloo's flat bottom", p.flow_rate / beverloo_rate(kBead),
                   1.0, kUnbounded, "1",
                   fmt::format("walls 7.8 deg from the vertical: mass flow; Beverloo {:.3f} kg/s",
                               beverloo_rate(kBead)));
  mass_flow.reference_text = "> 1";
  report.rows.push_back(mass_flow);
  const double needed = static_cast<double>(kExperimentBeads) * bead_mass(kBead) / kExperimentTime;
  report.rows.push_back(comparison_row("steady flow rate, 5 MPa", p.rates, needed, 0.15 * needed,
                                       "kg/s", "",
                                       "14,000 such beads in the experiment's 29.3 s; " + pours));
  if (full) {
    report.rows.push_back(comparison_row(
        "discharge time, 5 MPa", p.times, kExperimentTime, 0.10 * kExperimentTime, "s", "",
        fmt::format("experiment 29.3 s, the reference model {} s; until 95 % of what leaves has "
                    "left",
                    kReferenceModelTime)));
  }
  return report;
}

}  // namespace dmls::validation
