// Validation of the energy books: a bed heated by the energy-conserving gaussian source stores
// exactly what it absorbed when the plate is adiabatic, and what it absorbed less what the cold
// plate took when the plate conducts.

#include <cmath>

#include "validation/process_cases.hpp"

namespace dmls::validation {

namespace {

engine::ProcessSpec gaussian_process(Size size, bool adiabatic) {
  engine::ProcessSpec spec = reference_process(size);
  spec.bed.adiabatic_plate = adiabatic;
  auto& laser = std::get<engine::LaserSpec>(spec.stages[2]);
  laser.source = engine::SourceKind::gaussian;
  laser.absorptivity = 0.5;
  return spec;
}

double scan_on_time(const engine::ProcessSpec& spec) {
  const auto& laser = std::get<engine::LaserSpec>(spec.stages[2]);
  return engine::ScanPath(laser.scan).scanned_length() / laser.scan.speed;
}

}  // namespace

ValidationReport energy_balance_case(Size size) {
  ValidationReport report{"energy-balance", {}, 0.0};
  const engine::ProcessSpec adiabatic = gaussian_process(size, true);
  const ReadyBed bed = make_bed(adiabatic);
  const LaserRun closed = run_laser(adiabatic, bed);
  const engine::HeatLedger& a = closed.ledger;
  const double beam = std::get<engine::LaserSpec>(adiabatic.stages[2]).absorptivity *
                      std::get<engine::LaserSpec>(adiabatic.stages[2]).power;
  report.rows.push_back(relative_row("adiabatic bed: stored / absorbed", a.stored / a.absorbed, 1.0,
                                     1e-9, "1", "energy conservation"));
  report.rows.push_back(interval_row("adiabatic bed: lost to walls / absorbed",
                                     a.lost_to_walls / a.absorbed, -1e-15, 1e-15, "1",
                                     "no heat leaves"));
  // The beam is on for the scanned length over the speed; steps resolve its on/off switching.
  report.rows.push_back(relative_row("absorbed + missed, beam on", a.absorbed + closed.beam_missed,
                                     beam * scan_on_time(adiabatic), 0.01, "J",
                                     "eta P x beam-on time"));
  const engine::ProcessSpec cooled = gaussian_process(size, false);
  const LaserRun open = run_laser(cooled, bed);
  const engine::HeatLedger& c = open.ledger;
  report.rows.push_back(relative_row("cold plate: stored / (absorbed - lost)",
                                     c.stored / (c.absorbed - c.lost_to_walls), 1.0, 1e-9, "1",
                                     "energy conservation"));
  report.rows.push_back(interval_row("cold plate: lost / absorbed", c.lost_to_walls / c.absorbed,
                                     1e-12, 1.0, "1", "the plate takes some heat, not all"));
  return report;
}

}  // namespace dmls::validation
