// The reference model's three studies, each two laser runs on one bed: power (300 vs 100 W),
// speed (800 vs 1000 mm/s) and hatch (0.1 vs 0.2 mm). The rows check what the reference model
// reports and the model must reproduce; docs/validation.md puts every number beside the
// reference's and explains the differences.

#include "validation/process_cases.hpp"

namespace dmls::validation {

namespace {

using Change = void (*)(engine::LaserSpec&);

struct Pair {
  LaserRun first, second;
};

/// Runs the reference process and a variant of its laser on one bed.
Pair run_pair(Size size, Change change) {
  const engine::ProcessSpec base = reference_process(size);
  engine::ProcessSpec variant = base;
  change(std::get<engine::LaserSpec>(variant.stages[2]));
  const ReadyBed bed = make_bed(base);
  return {run_laser(base, bed), run_laser(variant, bed)};
}

double rise(double temperature) {
  return temperature - engine::PowderSpec{}.initial_temperature;
}

}  // namespace

ValidationReport paper_power_case(Size size) {
  const Pair p = run_pair(size, [](engine::LaserSpec& l) { l.power = 100.0; });
  ValidationReport report{"paper-power", {}, 0.0};
  report.rows.push_back(interval_row("peak mean rise, 300 W over 100 W",
                                     rise(p.first.peak_mean) / rise(p.second.peak_mean), 1.0, 3.0,
                                     "1",
                                     "hotter at 300 W (reference: 89/64 K = 1.39); at most "
                                     "linear, 3"));
  if (size == Size::full) {
    report.rows.push_back(relative_row("peak mean bed temperature, 300 W", p.first.peak_mean, 383.0,
                                       0.03, "K", "reference model, 300 W, 800 mm/s"));
  }
  return report;
}

ValidationReport paper_speed_case(Size size) {
  const Pair p = run_pair(size, [](engine::LaserSpec& l) { l.scan.speed = 1.0; });
  ValidationReport report{"paper-speed", {}, 0.0};
  report.rows.push_back(interval_row(
      "final mean rise, 1000 over 800 mm/s", rise(p.second.final_mean) / rise(p.first.final_mean),
      0.0, 0.999, "1", "cooler at the higher speed (reference: about 0.8)"));
  return report;
}

ValidationReport paper_hatch_case(Size size) {
  const Pair p = run_pair(size, [](engine::LaserSpec& l) { l.scan.hatch = 0.2e-3; });
  ValidationReport report{"paper-hatch", {}, 0.0};
  report.rows.push_back(interval_row("hatch modulation, 0.2 over 0.1 mm",
                                     p.second.hatch_modulation / p.first.hatch_modulation, 1.2,
                                     100.0, "1", "less uniform at the wider hatch (reference)"));
  report.rows.push_back(interval_row("scanned-surface std, 0.2 over 0.1 mm",
                                     p.second.scanned_std / p.first.scanned_std, 1.0, 100.0, "1",
                                     "less uniform at the wider hatch (reference)"));
  return report;
}

}  // namespace dmls::validation
