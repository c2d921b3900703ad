#pragma once
// Units as a reader expects them in tables and on axes: the store keeps SI (m, m/s, J/m^3), the
// report shows lengths in mm, speeds in mm/s and energy densities in J/mm^3.

#include <string>

namespace dmls::reports {

struct DisplayUnit {
  std::string unit;    ///< shown
  double scale = 1.0;  ///< shown value = SI value * scale
};

/// The unit to show a quantity stored in `si_unit` in ("" and "1" stay as they are).
DisplayUnit display_unit(const std::string& si_unit);

/// "name (unit)" for an axis or a column heading; "name" for dimensionless quantities.
std::string labelled(const std::string& name, const DisplayUnit& unit);

/// `value` to `digits` significant digits as a person writes it: plain decimals between 1e-4 and
/// 1e6 (1000 mm/s, not 1e+03) without trailing zeros, an exponent beyond; "–" when it is not
/// finite.
std::string rounded(double value, int digits);

/// An SI `value` in its display unit, with the unit: "190 W", "0.136 mm", "0.163".
std::string quantity(double value, const std::string& si_unit, int digits);

/// The display unit in ASCII (mm^2/s, J/mm^3), for files a spreadsheet may read in another
/// encoding than UTF-8.
std::string ascii_unit(const DisplayUnit& unit);

}  // namespace dmls::reports
