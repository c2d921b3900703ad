#pragma once
// Design sanity: what makes a campaign's answer meaningless, found before anything runs.
//
// A hatch study whose scan area holds one or two lines at most hatches only moves one line: the
// "effect of hatch" it measures is the step from one line to two. A response that the source
// clamps (the Rosenthal field is capped, so the peak particle temperature is the cap at every
// point) carries no information, and a spread of temperatures minimised under that cap rewards
// a surface saturated at it. Both are warnings, located at the key to change, printed by
// `check`, `--dry-run` and at the start of a campaign run.

#include <string>
#include <vector>

#include "campaign/plan/campaign_plan.hpp"
#include "config/diagnostic.hpp"

namespace dmls::campaign {

/// The fewest scan lines per layer a design may have everywhere without a warning.
inline constexpr int kMinimumScanLines = 3;

/// Scan lines of one layer: the beam-on lines of the ScanPath of a rectangle of this size with
/// lines at `angle` to the x axis (0 when not one fits).
long scan_lines(double area_length, double area_width, double hatch, double angle);

/// "laser.power = 163.3 W, laser.speed = 0.8444 m/s": the factor values of point `id` (from 1).
std::string point_values(const Plan& plan, int id);

/// What the checks before a run say of one point of the plan (id from 1): why its run would be
/// refused (empty when it can run) and its plausibility warnings.
struct DesignPointCheck {
  std::vector<config::Diagnostic> refused;
  std::vector<config::Diagnostic> warnings;
};

/// Checks point `id` of `plan` as it will run: the consistency rules, the process setup and the
/// engine's check of the process (simulation/plausibility.hpp for the warnings).
DesignPointCheck check_design_point(const config::Config& campaign, const Plan& plan, int id);

/// The plausibility warnings of the design points (simulation/plausibility.hpp) and the points
/// whose input would be refused when they run (a rule, a bed or snapshot volume above its limit,
/// a spot wider than the bed), each kind once with the number of points it concerns and the
/// first of them (those points, and the points on a bed that cannot be made, are recorded as
/// failed when they run); throws config::InputError (located at the factor, naming the first
/// point) when every point would be refused, which is a mistake in the input. With a powder.file
/// every point runs on the file's bed and only the input's own values are checked (the file is
/// not read again per point).
std::vector<config::Diagnostic> design_point_warnings(const config::Config& campaign,
                                                      const Plan& plan);

/// The warnings of a campaign's design, in file order (design_point_warnings among them).
std::vector<config::Diagnostic> design_warnings(const config::Config& campaign, const Plan& plan);

}  // namespace dmls::campaign
