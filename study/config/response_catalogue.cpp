#include "response_catalogue.hpp"

namespace dmls::config {

const std::vector<ResponseSpec>& response_specs() {
  static const std::vector<ResponseSpec> specs = {
      {"peak_mean_temperature", "K", "highest mean temperature of the whole bed over the run"},
      {"final_mean_temperature", "K", "mean temperature of the whole bed at the end"},
      {"peak_particle_temperature", "K", "highest temperature any particle reached"},
      {"temperature_std", "K",
       "standard deviation of the scanned surface's temperature at the end of the laser stage"},
      {"temperature_cv", "1", "temperature_std over the scanned surface's mean temperature"},
      {"hatch_nonuniformity", "K",
       "half the range of the scanned surface's temperature binned by phase across the hatch"},
      {"sintered_fraction", "1",
       "fraction of the scanned region's particles that reached the sintering temperature", 0.0,
       1.0},
      {"molten_fraction", "1",
       "fraction of the scanned region's particles that reached the liquidus", 0.0, 1.0},
      {"time_above_sintering", "s",
       "mean time the scanned region's particles spent at or above the sintering temperature"},
      {"absorbed_energy", "J", "energy put into the bed by the laser (absorbed or imposed)"},
      {"energy_density", "J/m^3", "volumetric energy density P / (v h t)"},
      {"build_rate", "m^2/s", "area scanned per second, v h"},
      {"wall_time", "s", "elapsed time of the point's simulation"},
      // Last, so that the records of stores written before it keep their positions.
      {"sintering_window_fraction", "1",
       "fraction of the hatched surface's particles whose peak temperature lies in the sintering "
       "window [sintering temperature, liquidus)",
       0.0, 1.0},
  };
  return specs;
}

const ResponseSpec* find_response(const std::string& name) {
  for (const ResponseSpec& s : response_specs()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace dmls::config
