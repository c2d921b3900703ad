#pragma once
// The responses of a design point: the numbers a campaign compares, fits and optimises.
//
// Each response has a name, a unit and a one-line definition (config/response_catalogue.hpp;
// docs/responses.md gives the formulas); they are computed here from a finished simulation. The
// scanned region is the bed under the scan rectangle; uniformity is measured on its surface at the
// end of the laser stage (the surface the beam sees and the next layer is built on).

#include <vector>

#include "config/response_catalogue.hpp"
#include "simulation/run_simulation.hpp"

namespace dmls::campaign {

/// One value per config::response_specs() entry, in that order (NaN where a response does not
/// apply, e.g. no laser).
std::vector<double> compute_responses(const simulation::SimulationResult& result);

/// The volumetric energy density E = P / (v h t), J/m^3, of the point's laser and layer.
double energy_density(double power, double speed, double hatch, double layer);

/// The build rate v h, m^2/s: the area the laser scans per second.
double build_rate(double speed, double hatch);

}  // namespace dmls::campaign
