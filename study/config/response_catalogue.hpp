#pragma once
// The responses a campaign records: each one's name, unit, one-line definition and range, in the
// order of the results table. The input schema offers their names and units (campaign.responses,
// thresholds, the objective, constraints, calibration rows) and campaign/responses.cpp computes
// their values in this order; the list lives here, in the lowest layer of the study, so that the
// schema need not reach up into the campaign code for it.

#include <limits>
#include <string>
#include <vector>

namespace dmls::config {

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

}  // namespace dmls::config
