#include "simulation_comparison.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "reports/display_units.hpp"

namespace dmls::reports {

namespace {

using nlohmann::json;

/// Four significant digits: temperatures to a kelvin, energies to a part in a thousand.
constexpr int kDigits = 4;
constexpr const char* kMissing = "–";

/// A number of summary.json at a JSON pointer ("/energy/absorbed"); NaN when absent (older
/// summaries lack after_laser) or not a number.
double at(const json& summary, const std::string& pointer) {
  const json::json_pointer where(pointer);
  if (!summary.contains(where)) return NAN;
  const json& value = summary.at(where);
  return value.is_number() ? value.get<double>() : NAN;
}

/// One headline number of summary.json.
struct Headline {
  const char* label;
  const char* pointer;
  const char* si_unit;  ///< "" for counts and ratios
  /// Whether B - A means something as a share of A: not for a number that is 0 but for rounding.
  bool relative = true;
};

constexpr Headline kHeadlines[] = {
    {"peak mean temperature", "/peak_mean_temperature", "K"},
    {"final mean temperature", "/final_mean_temperature", "K"},
    {"peak particle temperature", "/peak_particle_temperature", "K"},
    {"scanned surface mean temperature after the laser", "/after_laser/scanned_surface/mean", "K"},
    {"hatch modulation after the laser", "/after_laser/hatch_modulation", "K"},
    {"particles", "/particles/count", ""},
    {"sintered particles", "/particles/sintered", ""},
    {"molten particles", "/particles/molten", ""},
    {"boiled particles", "/particles/boiled", ""},
    {"absorbed energy", "/energy/absorbed", "J"},
    {"imposed energy", "/energy/imposed", "J"},
    {"stored energy", "/energy/stored", "J"},
    {"lost to walls", "/energy/lost_to_walls", "J"},
    {"radiated energy", "/energy/radiated", "J"},
    {"beam energy missed", "/energy/beam_missed", "J"},
    {"energy imbalance (relative)", "/energy/relative_imbalance", "", false},
    {"wall-clock time", "/wall_seconds", "s"},
};

std::string shown(double value, const std::string& unit) {
  if (!std::isfinite(value)) return kMissing;
  return quantity(value, unit, kDigits);
}

std::string bed_text(const SimulationSummary& s) {
  if (!s.bed) return kMissing;
  return fmt::format("{} × {} mm, layer {} mm", rounded(s.bed->length * 1e3, kDigits),
                     rounded(s.bed->width * 1e3, kDigits),
                     rounded(s.bed->layer_thickness * 1e3, kDigits));
}

std::string warnings_text(const SimulationSummary& s) {
  std::string text;
  for (const std::string& w : s.warnings) text += (text.empty() ? "" : "; ") + w;
  return text.empty() ? "none" : text;
}

}  // namespace

std::vector<ComparisonSection> simulation_sections(const SimulationSummary& first,
                                                   const SimulationSummary& second) {
  ComparisonTable table{"", {"", "A", "B", "B − A", "B − A (%)"}, {}, {ColumnAlignment::left}};
  table.rows.push_back({"bed", bed_text(first), bed_text(second), "", ""});
  for (const Headline& h : kHeadlines) {
    const double a = at(first.json, h.pointer);
    const double b = at(second.json, h.pointer);
    if (!std::isfinite(a) && !std::isfinite(b)) continue;
    const double difference = b - a;
    const std::string sign = difference > 0 ? "+" : "";
    table.rows.push_back(
        {h.label, shown(a, h.si_unit), shown(b, h.si_unit),
         std::isfinite(difference) ? sign + shown(difference, h.si_unit) : kMissing,
         h.relative && std::isfinite(difference) && a != 0.0
             ? sign + rounded(100.0 * difference / std::abs(a), 3)
             : kMissing});
  }
  ComparisonStatements warnings{{{"warnings", warnings_text(first), warnings_text(second)}}};
  return {{"Headline numbers (summary.json)", {table, warnings}}};
}

}  // namespace dmls::reports
