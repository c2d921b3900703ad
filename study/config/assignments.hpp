#pragma once
// Settings of numeric keys written as one text value, "laser.power = 300 W, laser.speed =
// 800 mm/s": how a calibration's observation names the process setting it was measured at.

#include <string>
#include <vector>

#include "config/schema.hpp"

namespace dmls::config {

/// One key set to a value: the key, its value in SI units and the value as written.
struct Assignment {
  std::string key{};
  double value = 0.0;
  std::string written{};
};

/// The comma-separated assignments of `text`, each "key = quantity": the key a numeric key of a
/// simulation input (not of a campaign or calibration section, not of an array of tables), the
/// quantity in its unit (a bare number is SI) and within its range, each key once. Throws
/// std::invalid_argument with a message saying which assignment is wrong and why.
std::vector<Assignment> parse_assignments(const std::string& text, const Schema& schema);

}  // namespace dmls::config
