#pragma once
// The responses of a design point: the numbers a campaign compares, fits and optimises.
//
// Each response has a name, a unit and a one-line definition (docs/responses.md gives the
// formulas); they are computed from a finished simulation. The scanned region is the bed under
// the scan rectangle; uniformity is measured on its surface at the end of the laser stage (the
// surface the beam sees and the next layer is built on).

#include <limits>
#include <string>
#include <vector>

#include "simulation/run_simulation.hpp"

namespace dmls::campaign {

struct ResponseSpec {
  std::string name;
  std::string unit;
  std::string definition;
  /// The values the response can take: every response is at least 0 (a temperature in kelvin,
  /// a spread, a time, an energy), a fraction at most 1. A surrogate's prediction may leave the
  /// range; the report draws it at the bound and says where (reports/campaign_plots.cpp).
  double minimum = 0.0;
  double maximum = std::numeric_limits<double>::infinity();
};

/// Every response, in the order of the results table.
const std::vector<ResponseSpec>& response_specs();
const ResponseSpec* find_response(const std::string& name);

/// One value per response_specs() entry (NaN where a response does not apply, e.g. no laser).
std::vector<double> compute_responses(const simulation::SimulationResult& result);

/// The volumetric energy density E = P / (v h t), J/m^3, of the point's laser and layer.
double energy_density(double power, double speed, double hatch, double layer);

/// The build rate v h, m^2/s: the area the laser scans per second.
double build_rate(double speed, double hatch);

}  // namespace dmls::campaign
