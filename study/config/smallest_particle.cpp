#include "smallest_particle.hpp"

#include <algorithm>
#include <cmath>

namespace dmls::config {

std::optional<SmallestParticle> smallest_particle(const Config& c) {
  if (c.has_value("powder.file") || !c.has_value("powder.diameter")) return std::nullopt;
  const std::string& kind = c.text("powder.distribution");
  const double d = c.real("powder.diameter");
  SmallestParticle smallest{d, d, "powder.diameter"};
  if (kind == "normal" || kind == "lognormal") {
    const char* spread = kind == "normal" ? "powder.diameter_sd" : "powder.log_sd";
    if (!c.has_value(spread)) return std::nullopt;
    smallest.typical =
        kind == "normal" ? d - 3.0 * c.real(spread) : d * std::exp(-3.0 * c.real(spread));
    smallest.bound.reset();
    smallest.bound_key.clear();
  } else if (kind == "table") {
    if (!c.has_value("powder.table_diameters") || c.real_list("powder.table_diameters").empty())
      return std::nullopt;
    const auto& list = c.real_list("powder.table_diameters");
    smallest.typical = *std::min_element(list.begin(), list.end());
    smallest.bound = smallest.typical;
    smallest.bound_key = "powder.table_diameters";
  }
  if (c.has_value("powder.diameter_min")) {
    const double low = c.real("powder.diameter_min");
    smallest.typical = std::max(smallest.typical, low);
    if (!smallest.bound) {  // a truncated normal or lognormal
      smallest.bound = low;
      smallest.bound_key = "powder.diameter_min";
    }
  }
  if (!(smallest.typical > 0.0)) smallest.typical = 0.1 * d;
  return smallest;
}

}  // namespace dmls::config
