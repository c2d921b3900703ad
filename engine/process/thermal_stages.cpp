// The thermal stages of a ProcessRun: laser (scan with a heat source) and hold (conduction).
//
// Both freeze the settled bed: its contact network is found once and heat is integrated alone
// with the thermal solver, at a step chosen from stability (or given, and then sub-stepped when
// unstable), never longer than the sampling interval, and for the laser short enough that the
// beam moves only a fraction of its radius per step.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <string_view>

#include "engine/contact/contact_coefficients.hpp"
#include "engine/laser/rosenthal.hpp"
#include "engine/laser/surface_beam.hpp"
#include "engine/laser/surface_depth.hpp"
#include "engine/laser/top_view.hpp"
#include "engine/parallel.hpp"
#include "engine/process/bed_walls.hpp"
#include "engine/process/process_run.hpp"
#include "engine/thermal/thermal_contacts.hpp"
#include "engine/thermal/thermal_solver.hpp"
#include "engine/thread_governor.hpp"

namespace dmls::engine {

namespace {

/// The frozen bed of a thermal stage: walls, contacts and the solver.
/// Whether the thermal steps of a bed of `p` are timed by the governor: below kMinParallelLoop
/// particles their loops run serially, and the thread count changes nothing.
bool governed(const Particles& p) {
  return static_cast<std::int64_t>(p.size()) >= kMinParallelLoop;
}

/// The surface beam of a laser stage with a surface source (its profile, absorbed power and
/// diameters); a Rosenthal stage is given none and makes no use of it.
SurfaceBeam surface_beam(const LaserSpec& s) {
  SurfaceBeam beam{BeamProfile::gaussian, s.absorptivity * s.power, s.spot_diameter};
  switch (s.source) {
    case SourceKind::rosenthal:
    case SourceKind::gaussian:
      break;
    case SourceKind::tophat:
      beam.profile = BeamProfile::tophat;
      break;
    case SourceKind::ring:
      beam.profile = BeamProfile::ring;
      beam.inner_diameter = s.ring_inner_diameter;
      break;
  }
  return beam;
}

struct FrozenBed {
  std::vector<Wall> walls;
  ThermalContacts contacts;
  ThermalSolver solver;
  std::unique_ptr<TopView> view;  ///< the bed seen from above, when a source or radiation needs it
  std::vector<double> exposed;    ///< per particle, m^2 (radiation)

  FrozenBed(const ProcessSpec& spec, const Particles& p, double layer_top, double max_diameter,
            bool need_view)
      : walls(bed_walls(spec.bed, layer_top, max_diameter, FarWall::overflow_edge)),
        contacts(find_thermal_contacts(p, ContactTable(spec.materials), walls, 0.0,
                                       spec.conductance, spec.thermal.paths.search_lens())),
        solver(spec.materials, spec.thermal, p) {
    if (!need_view && !spec.thermal.paths.radiation) return;
    const double r_min = p.empty() ? 1e-6 : *std::min_element(p.radius.begin(), p.radius.end());
    view = std::make_unique<TopView>(p, 0.0, spec.bed.length, 0.0, spec.bed.width,
                                     r_min / kPixelsPerRadius);
    if (spec.thermal.paths.radiation) exposed = view->visible_area(p.size());
  }
  HeatInputs inputs(const std::vector<double>* source) const {
    return {source, exposed.empty() ? nullptr : &exposed};
  }
};

/// The step of a thermal stage and how many stable sub-steps it takes.
struct ThermalStep {
  double step = 0.0;
  int substeps = 1;
  std::string note;
};

ThermalStep choose_step(const ProcessSpec& spec, double stable, double cap) {
  const double safe = spec.thermal_safety * stable;
  ThermalStep s;
  if (spec.thermal_step) {
    s.step = std::min(*spec.thermal_step, cap);
    s.substeps = static_cast<int>(std::max(1.0, std::ceil(s.step / safe)));
    s.note =
        fmt::format("time.thermal_step {:.3g} s in {} stable sub-step(s); stable limit {:.3g} s",
                    s.step, s.substeps, stable);
  } else {
    s.step = std::min(safe, cap);
    s.note = fmt::format("thermal step {:.3g} s ({} of the stable limit {:.3g} s{})", s.step,
                         spec.thermal_safety, stable, s.step < safe ? ", capped" : "");
  }
  return s;
}

/// Equal steps no longer than `longest` that end exactly at `duration`.
std::int64_t step_count(double duration, double longest) {
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(duration / longest - 1e-9)));
}

/// A laser over no powder would report a perfectly uniform (empty) bed: stop the run instead, so
/// that a campaign records the point as failed rather than as the best one.
void require_powder_under(const Particles& p, const ScanRectangle& area, int layer) {
  const auto under = [&](const Vec3& x) { return area.covers(x.x, x.y); };
  if (std::any_of(p.position.begin(), p.position.end(), under)) return;
  throw SimulationError(fmt::format(
      "layer {} laser: no powder lies under the scan area (x {:.4g}..{:.4g} mm, y {:.4g}..{:.4g} "
      "mm); the bed holds {} particles",
      layer, area.x_min * 1e3, area.x_max * 1e3, area.y_min * 1e3, area.y_max * 1e3, p.size()));
}

}  // namespace

void ProcessRun::laser(const LaserSpec& s, StageReport& report) {
  require_powder_under(particles_, s.scan.area, position_.layer);
  ScanSettings scan = s.scan;
  scan.hatch_angle = s.hatch_angle_of_layer(position_.layer);
  const ScanPath path(scan);
  observer_->scan_path(position_.layer, path);
  const bool surface = s.source != SourceKind::rosenthal;
  SetupThreads setup(thermal_governor_);
  FrozenBed bed(spec_, particles_, layer_top(), max_diameter(), surface);
  const double cap = std::min(s.beam_travel * 0.5 * s.spot_diameter / scan.speed,
                              sample_interval_for(path.duration()));
  const ThermalStep step =
      choose_step(spec_, bed.solver.stable_step(particles_, bed.contacts, bed.walls), cap);
  const SurfaceBeam beam = surface_beam(s);
  RosenthalSource field = rosenthal_source(spec_, s);
  const std::vector<double> depth = depth_below_surface(particles_, 2.0 * field.min_distance);
  std::vector<double> power(particles_.size(), 0.0);
  std::vector<double> target(particles_.size());
  const HeatLedger before = ledger_;
  begin_sampling(report.type, path.duration());
  const double start = time_;
  double missed = 0.0;
  const std::int64_t steps = step_count(path.duration(), step.step);
  const double dt = path.duration() / static_cast<double>(steps);
  const double sub = dt / step.substeps;
  std::int64_t n = 0;
  setup.end();
  run_governed(thermal_governor_, steps, governed(particles_), [&](std::int64_t chunk) {
    for (const std::int64_t end = n + chunk; n < end; ++n) {
      for (int k = 0; k < step.substeps; ++k) {
        const double t = static_cast<double>(n) * dt + k * sub;
        const BeamPose pose = path.at(t);
        if (surface) {
          std::fill(power.begin(), power.end(), 0.0);
          missed += deposit_beam(*bed.view, beam, pose, power).missed * sub;
          bed.solver.step(particles_, bed.contacts, bed.walls, sub, bed.inputs(&power));
        } else {
          bed.solver.step(particles_, bed.contacts, bed.walls, sub, bed.inputs(nullptr));
          rosenthal_targets(particles_, field, path.at(t + sub), depth, target);
          bed.solver.impose(particles_, target, s.keep_maximum);
        }
        ++report.steps;
      }
      time_ = start + static_cast<double>(n + 1) * dt;
      const BeamPose now = path.at(time_ - start);
      beam_x_ = now.x;
      beam_y_ = now.y;
      beam_on_ = now.on;
      // Measuring the stored energy sums every particle's enthalpy: only when someone looks.
      if (observation_due() || n + 1 == steps) {
        ledger_ = before;
        ledger_ += bed.solver.ledger(particles_);
      }
      beam_missed_ += missed;
      missed = 0.0;
      observe(report.type);
    }
  });
  beam_on_ = false;
  report.time_step = step.step;
  report.contacts = bed.contacts.pairs();
  report.note = step.note;
}

void ProcessRun::hold(const HoldSpec& s, StageReport& report) {
  conduct(s.duration, nullptr, report);
}

void ProcessRun::cool(const CoolSpec& s, StageReport& report) {
  conduct(s.max_duration, &s, report);
}

void ProcessRun::conduct(double duration, const CoolSpec* until, StageReport& report) {
  SetupThreads setup(thermal_governor_);
  FrozenBed bed(spec_, particles_, layer_top(), max_diameter(), false);
  const double cap = sample_interval_for(duration);
  const ThermalStep step =
      choose_step(spec_, bed.solver.stable_step(particles_, bed.contacts, bed.walls), cap);
  const HeatLedger before = ledger_;
  begin_sampling(report.type, duration);
  const double start = time_;
  const std::int64_t steps = step_count(duration, step.step);
  const double dt = duration / static_cast<double>(steps);
  const bool until_cool = until != nullptr;
  // The cool stage's measure: a serial pass in index order, so the same for any thread count.
  const auto measured = [&] {
    const std::vector<double>& t = particles_.temperature;
    if (t.empty()) return -std::numeric_limits<double>::infinity();
    if (until->measure == CoolMeasure::hottest) return *std::max_element(t.begin(), t.end());
    return std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(t.size());
  };
  const double end_temperature = until_cool ? until->end_temperature : 0.0;
  bool cooled = until_cool && measured() <= end_temperature;
  std::int64_t n = 0;
  setup.end();
  run_governed(thermal_governor_, cooled ? 0 : steps, governed(particles_),
               [&](std::int64_t chunk) {
                 for (const std::int64_t end = n + chunk; n < end && !cooled; ++n) {
                   for (int k = 0; k < step.substeps; ++k) {
                     bed.solver.step(particles_, bed.contacts, bed.walls, dt / step.substeps,
                                     bed.inputs(nullptr));
                     ++report.steps;
                   }
                   time_ = start + static_cast<double>(n + 1) * dt;
                   cooled = until_cool && measured() <= end_temperature;
                   if (observation_due() || n + 1 == steps || cooled) {
                     ledger_ = before;
                     ledger_ += bed.solver.ledger(particles_);
                   }
                   observe(report.type);
                 }
               });
  report.time_step = step.step;
  report.contacts = bed.contacts.pairs();
  report.note = step.note;
  if (!until_cool) return;
  const std::string_view measure = name_of(kCoolMeasures, until->measure);
  const std::string outcome =
      cooled ? fmt::format("{} cooled to {:.1f} K (at most {:g} K) in {:.4g} s", measure,
                           measured(), end_temperature, time_ - start)
             : fmt::format("{} still {:.1f} K after {:.4g} s, above the {:g} K it cools to",
                           measure, measured(), time_ - start, end_temperature);
  report.note = report.note.empty() ? outcome : outcome + "; " + report.note;
}

}  // namespace dmls::engine
