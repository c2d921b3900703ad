// The registry of validation cases.

#include <chrono>

#include "validation/mechanics_cases.hpp"
#include "validation/process_cases.hpp"
#include "validation/thermal_cases.hpp"

namespace dmls::validation {

namespace {

/// Wraps a case so that its report carries its wall-clock time.
std::function<ValidationReport(Size)> timed(ValidationReport (*run)(Size)) {
  return [run](Size size) {
    const auto start = std::chrono::steady_clock::now();
    ValidationReport report = run(size);
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  };
}

}  // namespace

const std::vector<ValidationCase>& validation_cases() {
  static const std::vector<ValidationCase> cases = {
      {"restitution", "normal impacts of two spheres and of a sphere on a wall, e = 0.3 to 0.9",
       timed(restitution_case)},
      {"contact-duration", "elastic impacts against the Hertz contact time",
       timed(contact_duration_case)},
      {"oblique-impact", "sliding oblique impacts and a sphere rolling or sliding down an incline",
       timed(oblique_impact_case)},
      {"energy-conservation", "elastic frictionless gas in a box: energy; a free cloud: momentum",
       timed(energy_conservation_case)},
      {"packing", "poured monodisperse beads: solid fraction and coordination number",
       timed(packing_case)},
      {"repose",
       "heaps poured in a slot: the angle of repose rises with sliding and rolling friction",
       timed(repose_case)},
      {"beverloo", "silo discharge through three or more outlets against Beverloo's law",
       timed(beverloo_case)},
      {"hopper",
       "the reference model's hopper read as a flat bin, the bead diameter fitted by Beverloo's "
       "law: 14,000 glass beads discharged in 29.3 s, two moduli",
       timed(hopper_case)},
      {"hopper-pyramid",
       "the reference model's hopper in its own shape, a pyramid (a mesh wall), nothing fitted: "
       "its discharge time against the experiment's 29.3 s",
       timed(hopper_pyramid_case)},
      {"sphere-pair-conduction",
       "two touching spheres relax to their mean as exp(-t/tau), h from the contact lens",
       timed(sphere_pair_conduction_case)},
      {"slab-conduction",
       "a packed column between a hot and a cold wall heats as the 1D heat equation says",
       timed(slab_conduction_case)},
      {"gas-gap-pair",
       "two spheres, and a sphere and a wall, at a fixed gap in argon: the gas path's conductance",
       timed(gas_gap_pair_case)},
      {"powder-conductivity",
       "a poured bed's k_eff in argon, helium and vacuum, to 1000 K, against "
       "Zehner-Schluender-Bauer",
       timed(powder_conductivity_case)},
      {"energy-balance",
       "a bed under the gaussian beam stores what it absorbs, less what a cold plate takes",
       timed(energy_balance_case)},
      {"rosenthal", "the imposed field equals the closed form of the moving point source",
       timed(rosenthal_case)},
      {"paper-power", "the reference model's study of laser power: 300 W against 100 W",
       timed(paper_power_case)},
      {"paper-speed", "the reference model's study of scan speed: 800 against 1000 mm/s",
       timed(paper_speed_case)},
      {"paper-hatch", "the reference model's study of hatch spacing: 0.1 against 0.2 mm",
       timed(paper_hatch_case)},
  };
  return cases;
}

const ValidationCase* find_validation_case(const std::string& name) {
  for (const ValidationCase& c : validation_cases()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace dmls::validation
