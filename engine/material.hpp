#pragma once
// Properties of one particle or wall material, in SI units.
//
// The engine's view of a material: what the contact, conduction and melting models need. The
// mechanics modulus may be softer than the true one (a common DEM practice that allows a larger
// time step); the true modulus is kept for the thermal contact area.

#include <cmath>
#include <limits>
#include <vector>

namespace dmls::engine {

/// A property tabulated against temperature: linear between points, constant beyond the ends.
struct TemperatureTable {
  std::vector<double> temperature;  ///< K, ascending
  std::vector<double> value;
  bool empty() const { return temperature.empty(); }
  double operator()(double t) const;
};

struct Material {
  double density = 7800.0;                  ///< kg/m^3
  double youngs_modulus = 190e9;            ///< Pa, true modulus
  double mechanics_youngs_modulus = 190e9;  ///< Pa, used by the contact forces
  double poisson_ratio = 0.3;
  double restitution = 0.7;
  double friction = 0.05;
  double rolling_friction = 0.0;
  double conductivity = 22.6;    ///< W/(m K)
  double heat_capacity = 460.0;  ///< J/(kg K)
  /// Melting range and latent heat: released through an apparent heat capacity between solidus
  /// and liquidus. latent_heat 0 switches melting off (the reference model).
  double solidus = 1677.0;                                         ///< K
  double liquidus = 1713.0;                                        ///< K
  double latent_heat = 0.0;                                        ///< J/kg
  double boiling_point = std::numeric_limits<double>::infinity();  ///< K; above it: flagged
  double emissivity = 0.0;  ///< of the exposed surface; used when radiation is switched on
  /// Optional temperature dependence; empty tables mean the constants above.
  TemperatureTable conductivity_table;
  TemperatureTable heat_capacity_table;

  double conductivity_at(double t) const {
    return conductivity_table.empty() ? conductivity : conductivity_table(t);
  }

  /// Shear modulus G = E / (2 (1 + nu)) of the mechanics modulus.
  double mechanics_shear_modulus() const {
    return mechanics_youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  }
};

/// The temperature counted as sintering for a material: the study's `sintering_temperature`
/// (thermal.sintering_temperature), or the material's solidus when that is NaN (unset).
inline double sintering_threshold(const Material& material, double sintering_temperature) {
  return std::isnan(sintering_temperature) ? material.solidus : sintering_temperature;
}

}  // namespace dmls::engine
