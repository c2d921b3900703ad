#pragma once
// What a DMLS process simulation is asked to do, in engine terms (SI units throughout).
//
// A ProcessSpec is a value: the materials, the bed, the powder and the stages of one layer's
// cycle, repeated `layers` times, each layer on top of the last. The study layer builds it from
// an input file; tests and validation cases build it directly.

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <variant>
#include <vector>

#include "engine/contact/contact_models.hpp"
#include "engine/insertion/size_distribution.hpp"
#include "engine/laser/rosenthal.hpp"
#include "engine/laser/scan_path.hpp"
#include "engine/material.hpp"
#include "engine/named_choice.hpp"
#include "engine/thermal/conductance.hpp"
#include "engine/thermal/thermal_solver.hpp"
#include "engine/unset.hpp"
#include "engine/walls/triangle_mesh.hpp"

namespace dmls::engine {

/// The build plate (z = 0, held at plate_temperature), the side walls at x = 0, x = length,
/// y = 0, y = width, and the powder layer the recoater leaves.
///
// The settings a user chooses have no default in this file (kUnset, refused by
// check_process_spec): the input schema holds them (study/config/input_schema.cpp), tests and
// validation cases state theirs. What stays here is the engine's own (the deposit's excess, the
// recoat's settling, the beam's step) and the switches and choices (enumerations, flags).
struct BedSpec {
  double length = kUnset;             ///< m
  double width = kUnset;              ///< m
  double wall_height = kUnset;        ///< m
  double layer_thickness = kUnset;    ///< m
  double plate_temperature = kUnset;  ///< K
  std::int32_t wall_material = 0;
  /// The plate exchanges no heat (an energy-balance check); otherwise it is held at
  /// plate_temperature and conducts.
  bool adiabatic_plate = false;
};

struct PowderSpec {
  std::optional<SizeDistribution> sizes;  ///< none until given: refused by check_process_spec
  std::int32_t material = 0;
  double initial_temperature = kUnset;  ///< K
};

/// Pour the layer's powder (with an excess for the recoater to remove) and let it settle until
/// the RMS particle speed falls below settle_speed, or max_duration has passed.
struct DepositSpec {
  double settle_speed = kUnset;  ///< m/s
  double max_duration = kUnset;  ///< s
  /// Poured solid volume over the layer's volume times a random packing fraction
  /// (kSettledSolidFraction): what the blade has to spare. 1.3 leaves a full layer after the
  /// sweep.
  double excess = 1.3;
};

/// A random loose packing: what poured powder settles to, for sizing a pour.
constexpr double kSettledSolidFraction = 0.6;

/// The solid volume `deposit` pours onto a bed whose surface lies `depth` below the layer's top
/// (at least one layer's thickness is filled): the excess times a settled layer of that depth.
inline double poured_solid_volume(const BedSpec& bed, const DepositSpec& deposit, double depth) {
  return deposit.excess * kSettledSolidFraction * bed.length * bed.width *
         std::max(depth, bed.layer_thickness);
}

/// A blade whose lower edge is at the layer height sweeps the bed along +x and pushes what lies
/// above it over the far wall; then the bed settles until it is at rest: the RMS particle speed
/// below settle_speed, or max_settle has passed.
struct RecoatSpec {
  double blade_speed = kUnset;  ///< m/s
  /// The bed the thermal stages freeze must be at rest: what the blade left last (near the
  /// overflow edge) keeps compacting for milliseconds. On the reference bed (30 um, 12,000
  /// particles) the contact count rises by 17 % from an RMS speed of 2 mm/s to 0.2 mm/s (reached
  /// 10.6 ms after the sweep) and by 1 % more up to 25 ms, where the few rattlers left keep the
  /// RMS speed near 0.1 mm/s (docs/process-model.md, "The DMLS cycle"); the input's
  /// stage.rest_speed, 0.2 mm/s unless set.
  double settle_speed = kUnset;  ///< m/s
  double max_settle = kUnset;    ///< s after the sweep
};

/// How a wall the input adds (MeshWallSpec) moves.
enum class WallMotion {
  fixed,  ///< stands still in the bed's frame through every deposit and recoat
  /// The recoater's blade, in place of the straight one: given in the blade's frame (x = 0 at
  /// its front when the sweep starts, z = 0 at its lower edge), placed at each layer's top and
  /// swept along +x at the recoat's blade speed, and gone after the sweep.
  blade,
};

/// A wall of any shape from CAD (an STL file) added to the bed's own: a fixture standing in the
/// bed (a dispenser, a baffle) or a recoater blade of its own profile (rounded, chamfered, a
/// roller's section). It takes part in the mechanical stages with the bed's wall material and
/// exchanges no heat; the thermal stages, which freeze the bed, do not see it.
struct MeshWallSpec {
  TriangleMesh mesh;
  WallMotion motion = WallMotion::fixed;
};

/// The laser's heat: Rosenthal's imposed field, or a surface beam of one profile
/// (engine/laser/surface_beam.hpp).
enum class SourceKind { rosenthal, gaussian, tophat, ring };

/// The sources by name (engine/named_choice.hpp), the reference model's first.
inline constexpr std::array kSourceKinds{
    NamedChoice<SourceKind>{SourceKind::rosenthal, "rosenthal",
                            "the reference model's imposed Rosenthal field, capped at "
                            "laser.max_temperature"},
    NamedChoice<SourceKind>{SourceKind::gaussian, "gaussian",
                            "an energy-conserving surface beam, gaussian of 1/e^2 diameter "
                            "laser.spot_diameter"},
    NamedChoice<SourceKind>{SourceKind::tophat, "tophat",
                            "an energy-conserving surface beam, uniform on the disc of "
                            "laser.spot_diameter"},
    NamedChoice<SourceKind>{SourceKind::ring, "ring",
                            "an energy-conserving surface beam, uniform on the annulus between "
                            "laser.ring_inner_diameter and laser.spot_diameter"},
};

struct LaserSpec {
  SourceKind source = kSourceKinds.front().kind;
  double power = kUnset;          ///< W
  double absorptivity = kUnset;   ///< of the beam's power, [0, 1]
  double spot_diameter = kUnset;  ///< m
  /// A ring's inner diameter, m, in [0, spot_diameter); read by the ring source only.
  double ring_inner_diameter = kUnset;
  ScanSettings scan;  ///< area, hatch, speed, pattern, corner, hatch angle of the first layer
  double layer_rotation = kUnset;  ///< added to the hatch angle per layer, rad
  /// Rosenthal: temperature cap (NaN: the powder's liquidus), depth below the bed surface of the
  /// imposed region (NaN: one mean particle diameter, the surface the beam sees), and whether a
  /// particle keeps the highest imposed temperature (true) or follows the field as the beam
  /// passes.
  double max_temperature = std::numeric_limits<double>::quiet_NaN();
  double depth = std::numeric_limits<double>::quiet_NaN();
  bool keep_maximum = true;
  /// The longest step a thermal step may take as a fraction of the spot radius over the speed.
  double beam_travel = 0.1;

  /// The scan lines' angle in `layer` (1-based): the first layer's, turned by the rotation once
  /// per layer since.
  double hatch_angle_of_layer(int layer) const {
    return scan.hatch_angle + (layer - 1) * layer_rotation;
  }
};

/// Conduction only, for `duration`.
struct HoldSpec {
  double duration = kUnset;  ///< s
};

/// What a cool stage watches: the bed's mean temperature (over its particles, the number
/// final_mean_temperature reports) or its hottest particle's.
enum class CoolMeasure { mean, hottest };

/// The measures by name (engine/named_choice.hpp), the default first.
inline constexpr std::array kCoolMeasures{
    NamedChoice<CoolMeasure>{CoolMeasure::mean, "mean",
                             "the bed's mean temperature over its particles (as "
                             "final_mean_temperature)"},
    NamedChoice<CoolMeasure>{CoolMeasure::hottest, "hottest",
                             "the hottest particle's temperature (in vacuum a particle with few "
                             "contacts may stay hot long after the bed has cooled)"},
};

/// Conduction only, until the bed has cooled to `end_temperature` (its mean or its hottest
/// particle, as `measure` says) or `max_duration` has passed: the dwell a machine keeps between
/// layers for the part to cool (an interlayer time set by temperature rather than by the clock).
/// Its steps are those of a hold of max_duration, so it ends on the first step at which the
/// measure is no hotter than end_temperature.
struct CoolSpec {
  double end_temperature = kUnset;  ///< K
  double max_duration = kUnset;     ///< s
  CoolMeasure measure = kCoolMeasures.front().kind;
};

using StageSpec = std::variant<DepositSpec, RecoatSpec, LaserSpec, HoldSpec, CoolSpec>;

/// False for every stage: a visit of StageSpec ends its chain of `if constexpr` branches with
/// `static_assert(kNoBranchFor<S>)`, so that a stage added to the variant without its branch
/// there fails to compile instead of running another stage's.
template <class Stage>
inline constexpr bool kNoBranchFor = false;

struct ProcessSpec {
  std::vector<Material> materials;  ///< the powder's and the walls' (indices into this list)
  BedSpec bed;
  PowderSpec powder;
  std::vector<StageSpec> stages;         ///< one layer's cycle
  std::vector<MeshWallSpec> mesh_walls;  ///< at most one of them a blade
  int layers = 1;
  double gravity = kUnset;         ///< m/s^2, along -z
  double mechanics_step = kUnset;  ///< s
  ContactModelChoice contact;      ///< the contact sub-models of deposit and recoat
  /// Thermal-only stages: this step (sub-stepped if unstable) or, unset, the stable step times
  /// thermal_safety.
  std::optional<double> thermal_step;
  double thermal_safety = kUnset;
  ConductanceSettings conductance;
  ThermalSettings thermal;
  /// Conduct heat during deposit and recoat too (coupled with the mechanics, DemSystem), so the
  /// fresh powder of a later layer warms on the hot bed below and the bed cools into the plate.
  /// Exactly nothing flows while powder, bed and plate share one temperature, so those stages
  /// then skip it. Materials with conductivity tables conduct in thermal stages only.
  bool mechanics_conduction = true;
  std::uint64_t seed = 1;
  /// Time between samples of the time series (NaN: 200 per stage) and between snapshots (NaN:
  /// at stage ends only).
  double sample_interval = std::numeric_limits<double>::quiet_NaN();
  double snapshot_interval = std::numeric_limits<double>::quiet_NaN();
};

/// Throws std::invalid_argument naming the first inconsistent value (a spot larger than the
/// bed, a hatch of zero, a scan area outside the bed, a negative time, a blade mesh that would
/// start inside the powder or leave a side of the bed unswept, ...).
void check_process_spec(const ProcessSpec& spec);

/// The part of check_process_spec about `mesh_walls`: at most one blade, a stage that recoats for
/// it, and a blade that starts at the bed's near end (its front at x = 0 in its frame), has its
/// lower edge at z = 0 and spans the bed's width.
void check_mesh_walls(const ProcessSpec& spec);

/// The Rosenthal field a laser stage of `spec` imposes: the powder material's constants, the
/// cap (laser max_temperature, else the liquidus), the imposed depth (else one diameter of the
/// mean particle volume, the powder's size scale) and the floor of R (half that diameter).
RosenthalSource rosenthal_source(const ProcessSpec& spec, const LaserSpec& laser);

}  // namespace dmls::engine
