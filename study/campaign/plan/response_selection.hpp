#pragma once
// Which responses a campaign keeps, and the limits a user checks them against.
//
// `campaign.responses` names the responses results.csv and campaign.h5 keep (unset: all of them,
// in responses() order); each `[[campaign.threshold]]` sets a lower and/or upper limit
// on one response (in its unit), and every finished point is marked as meeting all of them or not,
// with the limits it misses. Every response is still computed and kept in the point's own record,
// so changing the selection never needs a rerun.

#include <optional>
#include <string>
#include <vector>

#include "config/config.hpp"

namespace dmls::campaign {

struct ResponseThreshold {
  std::size_t response = 0;  ///< index into responses()
  std::optional<double> min{};
  std::optional<double> max{};
};

class ResponseSelection {
 public:
  /// From a checked campaign input (names are known responses).
  static ResponseSelection from_config(const config::Config& config);

  /// Indices into responses(), in that order.
  const std::vector<std::size_t>& kept() const { return kept_; }
  bool has_thresholds() const { return !thresholds_.empty(); }
  /// Empty when every threshold holds; otherwise the misses, "temperature_cv 0.412 > 0.3; ...".
  /// A NaN response misses its limits.
  std::string misses(const std::vector<double>& responses) const;

 private:
  std::vector<std::size_t> kept_;
  std::vector<ResponseThreshold> thresholds_;
};

}  // namespace dmls::campaign
