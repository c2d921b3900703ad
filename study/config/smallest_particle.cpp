#include "smallest_particle.hpp"

#include <algorithm>
#include <cmath>

namespace dmls::config {

std::optional<SmallestParticle> smallest_particle(const Config& c) {
  if (c.has_value("powder.file") || !c.has_value("powder.diameter")) return std::nullopt;
  const std::string& kind = c.text("powder.distribution");
  const double d = c.real("powder.diameter");
  SmallestParticle smallest{d, "powder.diameter", "powder.diameter"};
  const auto needs = [&](const char* key) { return !c.has_value(key); };
  if (kind == "normal") {
    if (needs("powder.diameter_sd")) return std::nullopt;
    smallest = {d - 3.0 * c.real("powder.diameter_sd"), "powder.diameter_sd",
                "powder.diameter - 3 powder.diameter_sd"};
  } else if (kind == "lognormal") {
    if (needs("powder.log_sd")) return std::nullopt;
    smallest = {d * std::exp(-3.0 * c.real("powder.log_sd")), "powder.log_sd",
                "powder.diameter exp(-3 powder.log_sd)"};
  } else if (kind == "table") {
    if (needs("powder.table_diameters") || c.real_list("powder.table_diameters").empty())
      return std::nullopt;
    const auto& list = c.real_list("powder.table_diameters");
    smallest = {*std::min_element(list.begin(), list.end()), "powder.table_diameters",
                "powder.table_diameters"};
  }
  if (c.has_value("powder.diameter_min") && c.real("powder.diameter_min") >= smallest.diameter) {
    smallest = {c.real("powder.diameter_min"), "powder.diameter_min", "powder.diameter_min"};
  }
  if (!(smallest.diameter > 0.0)) smallest.diameter = 0.1 * d;
  return smallest;
}

}  // namespace dmls::config
