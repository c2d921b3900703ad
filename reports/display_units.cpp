#include "display_units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dmls::reports {

DisplayUnit display_unit(const std::string& si_unit) {
  if (si_unit == "m") return {"mm", 1e3};
  if (si_unit == "m/s") return {"mm/s", 1e3};
  if (si_unit == "J/m^3" || si_unit == "J m-3") return {"J/mm³", 1e-9};
  if (si_unit == "m^2/s" || si_unit == "m2 s-1") return {"mm²/s", 1e6};
  if (si_unit == "1") return {"", 1.0};
  return {si_unit, 1.0};
}

std::string labelled(const std::string& name, const DisplayUnit& unit) {
  return unit.unit.empty() ? name : name + " (" + unit.unit + ")";
}

std::string rounded(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  const double magnitude = std::abs(value);
  if (magnitude != 0.0 && (magnitude < 1e-4 || magnitude >= 1e6)) {
    return fmt::format("{:.{}g}", value, digits);
  }
  // The decimals that leave `digits` significant ones, after rounding (999.7 is 1000, not 999.7).
  const double scaled = std::stod(fmt::format("{:.{}e}", value, digits - 1));
  const int exponent =
      scaled == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(scaled))));
  std::string text = fmt::format("{:.{}f}", scaled, std::max(0, digits - 1 - exponent));
  // Trailing zeros go, as %g drops them: 0.1 mm, not 0.100 mm; an id 7, not 7.0000.
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text == "-0" ? "0" : text;
}

std::string quantity(double value, const std::string& si_unit, int digits) {
  const DisplayUnit unit = display_unit(si_unit);
  const std::string number = rounded(value * unit.scale, digits);
  return unit.unit.empty() ? number : number + " " + unit.unit;
}

std::string ascii_unit(const DisplayUnit& unit) {
  std::string text;
  for (std::size_t i = 0; i < unit.unit.size(); ++i) {
    if (unit.unit.compare(i, 2, "²") == 0) {
      text += "^2";
      ++i;
    } else if (unit.unit.compare(i, 2, "³") == 0) {
      text += "^3";
      ++i;
    } else {
      text += unit.unit[i];
    }
  }
  return text;
}

}  // namespace dmls::reports
