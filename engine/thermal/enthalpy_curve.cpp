#include "enthalpy_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dmls::engine {

double TemperatureTable::operator()(double t) const {
  if (t <= temperature.front()) return value.front();
  if (t >= temperature.back()) return value.back();
  const auto upper = std::upper_bound(temperature.begin(), temperature.end(), t);
  const auto k = static_cast<std::size_t>(upper - temperature.begin());
  const double w = (t - temperature[k - 1]) / (temperature[k] - temperature[k - 1]);
  return value[k - 1] + w * (value[k] - value[k - 1]);
}

namespace {

void check_table(const TemperatureTable& table, const char* name) {
  if (table.empty()) return;
  if (table.temperature.size() != table.value.size()) {
    throw std::invalid_argument(std::string(name) +
                                " table: temperatures and values differ in count");
  }
  for (std::size_t k = 0; k < table.value.size(); ++k) {
    if (!(table.value[k] > 0.0) || !std::isfinite(table.value[k])) {
      throw std::invalid_argument(std::string(name) + " table: values must be positive");
    }
    if (k > 0 && !(table.temperature[k] > table.temperature[k - 1])) {
      throw std::invalid_argument(std::string(name) +
                                  " table: temperatures must increase strictly");
    }
  }
}

}  // namespace

EnthalpyCurve::EnthalpyCurve(const Material& m) {
  check_table(m.heat_capacity_table, "heat capacity");
  check_table(m.conductivity_table, "conductivity");
  const bool melting = m.latent_heat > 0.0;
  if (melting && !(m.liquidus > m.solidus)) {
    throw std::invalid_argument("latent heat needs a liquidus above the solidus");
  }
  std::vector<double> breaks = m.heat_capacity_table.temperature;
  if (melting) {
    breaks.push_back(m.solidus);
    breaks.push_back(m.liquidus);
  }
  if (breaks.empty()) breaks.push_back(0.0);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  const auto sensible = [&](double t) {
    return m.heat_capacity_table.empty() ? m.heat_capacity : m.heat_capacity_table(t);
  };
  const double latent_rate = melting ? m.latent_heat / (m.liquidus - m.solidus) : 0.0;
  const auto apparent_above = [&](double t) {  // value just above t
    return sensible(t) + (melting && t >= m.solidus && t < m.liquidus ? latent_rate : 0.0);
  };
  // Below the first break the capacity is constant, so h(0) = 0 there.
  capacity_below_ = sensible(breaks.front());
  double h = capacity_below_ * breaks.front();
  min_capacity_ = capacity_below_;
  for (std::size_t k = 0; k < breaks.size(); ++k) {
    const double t = breaks[k];
    const double c = apparent_above(t);
    double slope = 0.0;
    if (k + 1 < breaks.size()) {
      const double next = breaks[k + 1];
      slope = (sensible(next) - sensible(t)) / (next - t);
    }
    nodes_.push_back({t, h, c, slope});
    min_capacity_ = std::min(min_capacity_, c);
    if (k + 1 < breaks.size()) {
      const double dt = breaks[k + 1] - t;
      h += c * dt + 0.5 * slope * dt * dt;
    }
  }
}

std::size_t EnthalpyCurve::interval_of_temperature(double t) const {
  const auto upper = std::upper_bound(nodes_.begin(), nodes_.end(), t,
                                      [](double v, const Node& n) { return v < n.temperature; });
  return static_cast<std::size_t>(upper - nodes_.begin());  // 0: below the first node
}

double EnthalpyCurve::enthalpy(double t) const {
  const std::size_t k = interval_of_temperature(t);
  if (k == 0) return nodes_.front().enthalpy + (t - nodes_.front().temperature) * capacity_below_;
  const Node& n = nodes_[k - 1];
  const double tau = t - n.temperature;
  return n.enthalpy + n.capacity * tau + 0.5 * n.slope * tau * tau;
}

double EnthalpyCurve::temperature(double h) const {
  const auto upper = std::upper_bound(nodes_.begin(), nodes_.end(), h,
                                      [](double v, const Node& n) { return v < n.enthalpy; });
  if (upper == nodes_.begin()) {
    return nodes_.front().temperature + (h - nodes_.front().enthalpy) / capacity_below_;
  }
  const Node& n = *(upper - 1);
  const double dh = h - n.enthalpy;
  // Solve c tau + s tau^2 / 2 = dh in the form that stays accurate as s -> 0.
  const double root = std::sqrt(std::max(n.capacity * n.capacity + 2.0 * n.slope * dh, 0.0));
  return n.temperature + 2.0 * dh / (n.capacity + root);
}

double EnthalpyCurve::apparent_heat_capacity(double t) const {
  const std::size_t k = interval_of_temperature(t);
  if (k == 0) return capacity_below_;
  const Node& n = nodes_[k - 1];
  return n.capacity + n.slope * (t - n.temperature);
}

}  // namespace dmls::engine
