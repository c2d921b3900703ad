#pragma once
// The responses of a design point: the numbers a campaign compares, fits and optimises.
//
// Every response is one entry of responses(): its name, unit, one-line definition, its value
// computed from a finished simulation, and its range (docs/responses.md gives the formulas).
// Adding a response is adding an entry; the results table, the stores and the input's choices
// (study_schema.cpp) all follow the table. The scanned region is the bed under the scan
// rectangle; uniformity is measured on its surface at the end of the laser stage (the surface
// the beam sees and the next layer is built on).

#include <limits>
#include <string>
#include <vector>

#include "simulation/run_simulation.hpp"

namespace dmls::campaign {

/// What the responses are computed from (responses.cpp): a point's finished simulation and the
/// quantities several responses share, found once per point.
struct ResponseSource;

/// A response a campaign records: the column of the results table and the store, the value it
/// holds for a finished simulation (NaN where the response does not apply, e.g. no laser), and
/// the values it can take, which a surrogate's prediction may leave (the report draws it at the
/// bound and says where: reports/campaign_plots.cpp).
struct Response {
  std::string name;
  std::string unit;  ///< SI
  std::string definition;
  double (*value)(const ResponseSource&) = nullptr;
  /// Every response is at least 0 (a temperature in kelvin, a spread, a time, an energy), a
  /// fraction at most 1.
  double minimum = 0.0;
  double maximum = std::numeric_limits<double>::infinity();
};

/// Every response, in the order of the results table and of a point's record.
const std::vector<Response>& responses();
/// The response of that name, or nullptr.
const Response* find_response(const std::string& name);
/// The position in responses() (and in a point's record) of a response the input named: the
/// schema offered only these names, so another is a logic error (std::logic_error).
std::size_t response_index(const std::string& name);

/// One value per responses() entry, in that order.
std::vector<double> compute_responses(const simulation::SimulationResult& result);

/// The volumetric energy density E = P / (v h t), J/m^3, of the point's laser and layer.
double energy_density(double power, double speed, double hatch, double layer);

/// The build rate v h, m^2/s: the area the laser scans per second.
double build_rate(double speed, double hatch);

}  // namespace dmls::campaign
