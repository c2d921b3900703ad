// The declaration of every input key. docs/input-reference.md is generated from this file
// (`dmls-study reference`); a test fails when the committed reference is out of date.

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/contact/contact_models.hpp"
#include "engine/laser/scan_path.hpp"
#include "engine/process/process_spec.hpp"
#include "engine/thermal/conductance.hpp"
#include "engine/thermal/gas.hpp"
#include "key_builder.hpp"
#include "material_presets.hpp"

namespace dmls::config {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::vector<Section> sections() {
  return {
      {"material", "Powder material. Keys not set in the file come from `preset`.", false, "",
       false},
      {"powder", "Particle size distribution of the powder.", false, "", false},
      {"bed", "Build plate, bed walls and the powder layer.", false, "", false},
      {"laser", "Beam, heat source model and scan path.", false, "", false},
      {"contact",
       "The contact model of deposit and recoat, composed of sub-models chosen by name (as "
       "LIGGGHTS' `model ... tangential ... rolling_friction ...`). The material's moduli, "
       "restitution and friction are its coefficients.",
       false, "", false},
      {"thermal", "Heat paths, conduction and the melting model.", false, "", false},
      {"atmosphere", "The gas in the powder's pores (the gas heat path).", false, "", false},
      {"time", "Time steps of the mechanical and thermal integration.", false, "", false},
      {"output", "What is written and how often.", false, "", false},
      {"stage",
       "The process stages, in order (`[[stage]]`, one table per stage). Without any, the "
       "reference cycle runs: deposit, recoat, laser, hold.",
       true, "type", false},
      {"wall",
       "Walls of any shape from CAD added to the bed's own (`[[wall]]`, one table per wall): a "
       "triangle mesh read from an STL file, standing in the bed through every deposit and "
       "recoat or carried by the recoater in place of its straight blade. The bed's wall material; "
       "no heat exchange.",
       true, "type", false},
      {"campaign", "A parameter study: its name and random seed.", false, "", true},
      {"campaign.threshold",
       "Limits a point's responses must meet (`[[campaign.threshold]]`): `min` and/or `max` in "
       "the response's unit. results.csv marks each finished point as meeting them all or lists "
       "what it misses.",
       true, "", true},
      {"design", "How the design points are drawn.", false, "", true},
      {"design.factor",
       "The factors of the design (`[[design.factor]]`, one table per factor): any numeric key "
       "by its dotted name, with bounds in that key's unit.",
       true, "", true},
      {"surrogate", "The response-surface model fitted to the results.", false, "", true},
      {"optimize", "What the surrogate is optimised for, and the refinement and verification runs.",
       false, "", true},
      {"optimize.variable",
       "The factors the optimisation varies (`[[optimize.variable]]`, one table per factor), "
       "optionally within narrowed bounds. Without any, every factor that is not fixed varies.",
       true, "", true},
      {"optimize.fixed",
       "Factors held at a value during the optimisation (`[[optimize.fixed]]`), in the factor's "
       "unit.",
       true, "", true},
      {"optimize.constraint",
       "Constraints on a response or a derived column (`[[optimize.constraint]]`): `min` and/or "
       "`max` in the response's unit. Derived columns (energy_density, build_rate) are computed "
       "exactly; other responses from their surrogates.",
       true, "", true},
      {"report", "The report written at the end of a campaign.", false, "", true},
      {"calibration",
       "Fitting model parameters nobody measured to measurements (`dmls-study calibrate FILE`): "
       "the simulation input above, the parameters to fit and the observations to fit them to "
       "(docs/calibration.md).",
       false, "", false, true},
      {"calibration.parameter",
       "A parameter to fit (`[[calibration.parameter]]`, one table per parameter): any numeric "
       "key by its dotted name, with bounds and an optional prior in that key's unit.",
       true, "", false, true},
      {"calibration.observation",
       "A measurement (`[[calibration.observation]]`, one table per row): the process setting it "
       "was measured at, the response, the value with its standard uncertainty, or the ratio of "
       "the response at two settings.",
       true, "", false, true},
  };
}

std::vector<KeySpec> material_keys() {
  return {
      key("material.preset")
          .choice(material_preset_names())
          .fallback(std::string("15-5PH"))
          .doc("named material whose properties fill the keys below (docs/materials.md)"),
      key("material.density")
          .quantity("kg/m^3")
          .positive()
          .from_preset()
          .doc("solid density of the powder material"),
      key("material.youngs_modulus")
          .quantity("Pa")
          .positive()
          .from_preset()
          .doc("true Young's modulus; sets the thermal contact area"),
      key("material.mechanics_youngs_modulus")
          .quantity("Pa")
          .positive()
          .fallback(5e6)
          .doc("softened modulus of the contact mechanics, for a time step ~200 times longer "
               "than the true modulus allows; conduction still uses the true modulus (area "
               "correction)"),
      key("material.poisson_ratio")
          .quantity("1")
          .range(-1.0, 0.5, true, true)
          .from_preset()
          .doc("Poisson's ratio"),
      key("material.restitution")
          .quantity("1")
          .range(0.0, 1.0, true)
          .from_preset()
          .doc("coefficient of restitution of particle-particle and particle-wall impacts"),
      key("material.friction")
          .quantity("1")
          .non_negative()
          .from_preset()
          .doc("Coulomb sliding friction coefficient"),
      key("material.rolling_friction")
          .quantity("1")
          .non_negative()
          .from_preset()
          .doc("rolling resistance coefficient (constant directional torque); 0 disables it"),
      key("material.conductivity")
          .quantity("W/(m.K)")
          .positive()
          .from_preset()
          .doc("thermal conductivity of the solid"),
      key("material.heat_capacity")
          .quantity("J/(kg.K)")
          .positive()
          .from_preset()
          .doc("specific heat capacity of the solid"),
      key("material.solidus")
          .quantity("K")
          .positive()
          .from_preset()
          .doc("solidus temperature: melting starts; default sintering threshold"),
      key("material.liquidus")
          .quantity("K")
          .positive()
          .from_preset()
          .doc("liquidus temperature: fully molten; default cap of the Rosenthal field"),
      key("material.latent_heat")
          .quantity("J/kg")
          .non_negative()
          .from_preset()
          .doc("latent heat of fusion, released between solidus and liquidus"),
      key("material.boiling_point")
          .quantity("K")
          .positive()
          .from_preset()
          .doc("boiling point; particles above it are flagged"),
      key("material.temperature_dependent")
          .flag()
          .fallback(false)
          .doc("true: the preset's conductivity and heat-capacity tables (docs/materials.md) fill "
               "the table keys below that the file leaves unset, and a preset without them is "
               "refused; false: the constants above unless the file gives tables (the reference "
               "model)"),
      key("material.conductivity_table_temperatures")
          .quantity_list("K")
          .optional()
          .doc("temperatures of a conductivity table (ascending); unset: constant conductivity, "
               "or the preset's table when temperature_dependent is true"),
      key("material.conductivity_table_values")
          .quantity_list("W/(m.K)")
          .optional()
          .doc("conductivity at each table temperature; linear between, constant beyond"),
      key("material.heat_capacity_table_temperatures")
          .quantity_list("K")
          .optional()
          .doc("temperatures of a heat-capacity table (ascending); unset: constant heat capacity, "
               "or the preset's table when temperature_dependent is true"),
      key("material.heat_capacity_table_values")
          .quantity_list("J/(kg.K)")
          .optional()
          .doc("heat capacity at each table temperature; linear between, constant beyond"),
      key("material.emissivity")
          .quantity("1")
          .fraction()
          .from_preset()
          .doc("total emissivity of the powder surface, for the optional radiation loss"),
  };
}

std::vector<KeySpec> powder_keys() {
  return {
      key("powder.distribution")
          .choice({"mono", "normal", "lognormal", "table"})
          .fallback(std::string("mono"))
          .doc("particle size distribution"),
      key("powder.diameter")
          .quantity("m")
          .positive()
          .fallback(30e-6)
          .doc("diameter (mono), mean diameter (normal) or median diameter (lognormal)"),
      key("powder.diameter_sd")
          .quantity("m")
          .positive()
          .optional()
          .doc("standard deviation of the diameter; required by `normal`"),
      key("powder.log_sd")
          .quantity("1")
          .positive()
          .optional()
          .doc("standard deviation of ln(diameter); required by `lognormal`"),
      key("powder.diameter_min")
          .quantity("m")
          .positive()
          .optional()
          .doc("smallest diameter drawn (truncation); unset: no lower truncation"),
      key("powder.diameter_max")
          .quantity("m")
          .positive()
          .optional()
          .doc("largest diameter drawn (truncation); unset: no upper truncation"),
      key("powder.table_diameters")
          .quantity_list("m")
          .positive()
          .optional()
          .doc("diameters of the discrete size classes; required by `table`"),
      key("powder.table_mass_fractions")
          .quantity_list("1")
          .fraction()
          .optional()
          .doc("mass fraction of each size class (sums to 1); required by `table`"),
      key("powder.seed")
          .integer()
          .non_negative()
          // The engine value type's own default: one declaration for both.
          .fallback(static_cast<std::int64_t>(engine::ProcessSpec{}.seed))
          .doc("seed of the pour of a single simulation (`dmls-study simulate`): another seed, "
               "another bed of the same powder; a campaign's or a calibration's beds take theirs "
               "from campaign.seed or calibration.seed"),
      key("powder.file")
          .path()
          .optional()
          .doc("CSV of particles (x, y, z, radius[, vx, vy, vz, temperature]) used instead of "
               "depositing powder"),
  };
}

std::vector<KeySpec> bed_keys() {
  return {
      key("bed.length").quantity("m").positive().fallback(1.8e-3).doc("bed size along x"),
      key("bed.width").quantity("m").positive().fallback(0.9e-3).doc("bed size along y"),
      key("bed.height")
          .quantity("m")
          .positive()
          .fallback(0.6e-3)
          .doc("height of the side walls above the build plate"),
      key("bed.layer_thickness")
          .quantity("m")
          .positive()
          .fallback(0.2e-3)
          .doc("thickness of the powder layer left by the recoater"),
      key("bed.layers")
          .integer()
          .range(1, kMaximumLayers)
          // The engine value type's own default: one declaration for both.
          .fallback(std::int64_t{engine::ProcessSpec{}.layers})
          .doc("number of deposit-recoat-laser-hold cycles, each on top of the last"),
      key("bed.initial_temperature")
          .quantity("K")
          .positive()
          .fallback(294.16)
          .doc("temperature of the powder when deposited (T0)"),
      key("bed.plate_temperature")
          .quantity("K")
          .positive()
          .fallback(294.16)
          .doc("fixed temperature of the build plate"),
      key("bed.adiabatic_plate")
          .flag()
          .fallback(false)
          .doc("the plate exchanges no heat (instead of being held at bed.plate_temperature)"),
      key("bed.gravity")
          .quantity("m/s^2")
          .non_negative()
          .fallback(9.81)
          .doc("gravitational acceleration, along -z"),
  };
}

/// A key choosing from one of the engine's registries (engine/named_choice.hpp): its words, its
/// default (the registry's first) and, for the key's description, what each word means.
template <class Family>
KeyBuilder choice_key(std::string name, const Family& family, std::string what) {
  std::string doc = what + ":";
  for (const auto& entry : family) {
    doc +=
        fmt::format(" {} = {}{}", entry.name, entry.summary, &entry == &family.back() ? "" : ";");
  }
  return key(std::move(name))
      .choice(engine::choice_names(family))
      .fallback(std::string(family.front().name))
      .doc(std::move(doc));
}

std::vector<KeySpec> laser_keys() {
  return {
      choice_key("laser.source", engine::kSourceKinds, "heat source"),
      key("laser.power").quantity("W").positive().fallback(300.0).doc("laser power P"),
      key("laser.speed").quantity("m/s").positive().fallback(0.8).doc("scan speed v"),
      key("laser.hatch")
          .quantity("m")
          .positive()
          .fallback(0.1e-3)
          .doc("hatch spacing h between neighbouring scan lines"),
      key("laser.spot_diameter")
          .quantity("m")
          .positive()
          .fallback(300e-6)
          .doc("beam spot diameter"),
      key("laser.ring_inner_diameter")
          .quantity("m")
          .non_negative()
          .optional()
          .doc("inner diameter of the ring source's annulus, below laser.spot_diameter (its "
               "outer one); needed by laser.source = \"ring\", read by no other source"),
      key("laser.absorptivity")
          .quantity("1")
          .fraction()
          .fallback(1.0)
          .doc("fraction eta of the laser power absorbed by the powder"),
      key("laser.max_temperature")
          .quantity("K")
          .positive()
          .optional()
          .doc("cap of the Rosenthal temperature; unset: material.liquidus"),
      key("laser.rosenthal_depth")
          .quantity("m")
          .positive()
          .optional()
          .doc("depth below the bed surface down to which the Rosenthal field is imposed; unset: "
               "one particle diameter (the surface the beam sees)"),
      key("laser.rosenthal_update")
          .choice({"maximum", "follow"})
          // The engine value type's own default: one declaration for both.
          .fallback(std::string(engine::LaserSpec{}.keep_maximum ? "maximum" : "follow"))
          .doc("maximum: a particle keeps the highest imposed temperature; follow: it takes the "
               "field's value while under the spot"),
      choice_key("laser.pattern", engine::kScanPatterns, "order of the scan lines"),
      key("laser.jump_speed")
          .quantity("m/s")
          .positive()
          .fallback(7.0)
          .doc("speed of the beam between lines of a unidirectional scan (beam off)"),
      choice_key("laser.start_corner", engine::kStartCorners,
                 "corner of the scan rectangle where the scan starts"),
      key("laser.hatch_angle")
          .quantity("rad")
          .range(-360 * kDegree, 360 * kDegree)
          .fallback(0.0)
          .doc("angle of the scan lines to the x axis (\"90 deg\" scans along y)"),
      key("laser.layer_rotation")
          .quantity("rad")
          .range(-360 * kDegree, 360 * kDegree)
          .fallback(67 * kDegree)
          .doc("rotation of the hatch angle from one layer to the next"),
      key("laser.shift_x")
          .quantity("m")
          .range(-1.0, 1.0)
          .fallback(0.0)
          .doc("translation of the scan rectangle along x (a campaign's replicates draw it)"),
      key("laser.shift_y")
          .quantity("m")
          .range(-1.0, 1.0)
          .fallback(0.0)
          .doc("translation of the scan rectangle along y (a campaign's replicates draw it)"),
      key("laser.margin")
          .quantity("m")
          .non_negative()
          .fallback(0.15e-3)
          .doc("distance between the scan rectangle and the bed walls"),
  };
}

std::vector<KeySpec> contact_keys() {
  return {
      choice_key("contact.normal", engine::kNormalModels, "normal force"),
      choice_key("contact.damping", engine::kDampingModels, "normal and tangential damping"),
      choice_key("contact.tangential", engine::kTangentialModels, "tangential force"),
      choice_key("contact.rolling", engine::kRollingModels, "rolling resistance"),
      key("contact.impact_speed")
          .quantity("m/s")
          .positive()
          .fallback(0.1)
          .doc("typical impact speed of the powder (falling a few tenths of a millimetre): the "
               "time-step check's collision, and where a hooke spring has Hertz's peak overlap"),
  };
}

std::vector<KeySpec> thermal_keys() {
  return {
      choice_key("thermal.conduction", engine::kConductanceModels, "contact conductance"),
      key("thermal.area_correction")
          .flag()
          // The engine value type's own default: one declaration for both.
          .fallback(engine::ConductanceSettings{}.area_correction)
          .doc("scale the softened overlap to the true modulus' (Y*_soft/Y*_true)^(2/3) for the "
               "contact area"),
      key("thermal.latent_heat")
          .flag()
          .fallback(true)
          .doc("release material.latent_heat between solidus and liquidus; false: the reference "
               "model (no melting)"),
      key("thermal.mechanics_conduction")
          .flag()
          // The engine value type's own default: one declaration for both.
          .fallback(engine::ProcessSpec{}.mechanics_conduction)
          .doc("conduct heat during deposit and recoat as well, coupled with the mechanics (a "
               "later layer's powder warms on the hot bed); skipped while everything is at one "
               "temperature"),
      key("thermal.paths")
          .choice_list({"contact", "gas", "radiation"})
          .fallback(std::vector<std::string>{"contact", "gas"})
          .doc("heat paths of the thermal stages (laser, hold, cool): contact (through the contact "
               "spot), gas "
               "(through the gas lens around each contact, touching or not; nothing in vacuum, "
               "see [atmosphere]), radiation (across the same lens, and from the exposed surface "
               "to the chamber; material.emissivity)"),
      key("thermal.lens")
          .quantity("1")
          .range(0.0, 2.0, true)
          .fallback(0.2)
          .doc("thickness of each particle's gas shell relative to its radius: the gas and "
               "radiation paths act where two shells overlap (Rong and Horio; MFiX-DEM's 0.2)"),
      key("thermal.ambient_temperature")
          .quantity("K")
          .positive()
          .fallback(294.16)
          .doc("temperature of the chamber the exposed surface radiates to"),
      key("thermal.sintering_temperature")
          .quantity("K")
          .positive()
          .optional()
          .doc("temperature counted as sintering in the responses; unset: material.solidus"),
  };
}

/// "vacuum" (no gas path, the reference model) and every gas the engine has properties of.
std::vector<std::string> gas_choices() {
  std::vector<std::string> names{"vacuum"};
  for (const engine::Gas& gas : engine::gas_presets()) names.emplace_back(gas.name);
  return names;
}

std::vector<KeySpec> atmosphere_keys() {
  return {
      key("atmosphere.gas")
          .choice(gas_choices())
          .fallback(std::string("vacuum"))
          .doc("gas filling the pores (conductivity k(T) in docs/process-model.md); vacuum: no gas "
               "path, the reference model"),
      key("atmosphere.pressure")
          .quantity("Pa")
          .range(0.0, 1e7, true)
          .fallback(101325.0)
          .doc("gas pressure; below about 10 kPa the gaps near each contact conduct less as the "
               "gas's mean free path grows (Knudsen regime)"),
      key("atmosphere.accommodation")
          .quantity("1")
          .range(0.0, 1.0, true)
          .optional()
          .doc("thermal accommodation coefficient of the gas on the powder's surface; unset: the "
               "gas's value on steel at room temperature (Song and Yovanovich's correlation)"),
  };
}

std::vector<KeySpec> time_and_output_keys() {
  return {
      key("time.step")
          .quantity("s")
          .positive()
          .optional()
          .doc("mechanics time step; unset: 15 % of the Rayleigh time"),
      key("time.force_step")
          .flag()
          .fallback(false)
          .doc("run even when time.step exceeds the Rayleigh time"),
      key("time.thermal_step")
          .quantity("s")
          .positive()
          .optional()
          .doc("time step of thermal-only stages; unset: chosen from stability"),
      key("time.thermal_safety")
          .quantity("1")
          .range(0.0, 1.0, true)
          .fallback(0.5)
          .doc("fraction of the stability limit m*c/sum(h) used by the automatic thermal step"),
      key("output.directory")
          .path()
          .optional()
          .doc("output directory, relative to the input file; `-o` overrides it; unset: "
               "out/<campaign.name> for a campaign, out/<input file name> for a simulation"),
      key("output.snapshot_interval")
          .quantity("s")
          .positive()
          .optional()
          .doc("time between particle snapshots; unset: at stage ends only"),
      key("output.timeseries_interval")
          .quantity("s")
          .positive()
          .optional()
          .doc("time between rows of the time series; unset: a 200th of each stage's longest "
               "duration (a scan path's, a hold's; a deposit's, a cool stage's or a recoat's "
               "time limit, so that one ending early has fewer rows)"),
  };
}

std::vector<KeySpec> stage_keys() {
  return {
      key("stage.type")
          .choice({"deposit", "recoat", "laser", "hold", "cool"})
          .required()
          .doc("what the stage does"),
      key("stage.settle_speed")
          .quantity("m/s")
          .positive()
          .fallback(1e-3)
          .only_for({"deposit"})
          .doc("deposition ends when the RMS particle speed falls below this"),
      key("stage.max_duration")
          .quantity("s")
          .positive()
          .fallback(0.05)
          .only_for({"deposit", "cool"})
          .doc("a deposit ends at this time even if the bed is still moving, a cool stage even "
               "if the bed is still hotter than stage.end_temperature"),
      key("stage.blade_speed")
          .quantity("m/s")
          .positive()
          .fallback(0.1)
          .only_for({"recoat"})
          .doc("speed of the recoater blade"),
      key("stage.rest_speed")
          .quantity("m/s")
          .positive()
          .fallback(2e-4)
          .only_for({"recoat"})
          .doc("after the sweep the bed settles until its RMS particle speed falls below this: at "
               "rest, since the thermal stages freeze it (from 2 to 0.2 mm/s the reference bed "
               "gains 17 % of its contacts; docs/process-model.md)"),
      key("stage.max_settle")
          .quantity("s")
          .positive()
          .fallback(0.05)
          .only_for({"recoat"})
          .doc("the settling after the sweep ends at this time even if the bed is still moving "
               "(with a warning)"),
      key("stage.duration")
          .quantity("s")
          .positive()
          .fallback(1e-3)
          .only_for({"hold"})
          .doc("holding time (conduction only)"),
      key("stage.end_temperature")
          .quantity("K")
          .positive()
          .required()
          .only_for({"cool"})
          .doc("a cool stage (conduction only) ends once its measure (stage.cool_measure) is "
               "no hotter than this, or at stage.max_duration"),
      choice_key("stage.cool_measure", engine::kCoolMeasures, "what a cool stage watches")
          .only_for({"cool"}),
  };
}

std::vector<KeySpec> wall_keys() {
  return {
      key("wall.type").choice({"mesh"}).required().doc("the wall's geometry: a triangle mesh"),
      key("wall.file")
          .path()
          .required()
          .doc("STL file (ASCII or binary) of the mesh: a welded surface, each edge shared by at "
               "most two triangles"),
      key("wall.length_unit")
          .quantity("m")
          .positive()
          .fallback(1e-3)
          .doc("the length of one unit of the file's coordinates (STL carries no unit; most CAD "
               "exports are in millimetres)"),
      key("wall.motion")
          .choice({"fixed", "blade"})
          .fallback(std::string("fixed"))
          .doc("`fixed`: stands where the file puts it, in the bed's frame (the plate at z = 0, "
               "the bed from x = 0 to bed.length and y = 0 to bed.width); `blade`: the recoater's "
               "blade, in the blade's frame (front at x = 0, lower edge at z = 0, spanning the "
               "bed's width), placed at each layer's top and swept at the recoat's blade speed"),
  };
}

std::vector<std::string> response_names(const Vocabulary& vocabulary) {
  std::vector<std::string> names;
  for (const NamedQuantity& response : vocabulary.responses) names.push_back(response.name);
  return names;
}

std::vector<KeySpec> campaign_keys(const Vocabulary& vocabulary) {
  return {
      key("campaign.name")
          .text()
          .optional()
          .doc("name of the campaign; unset: the file name without extension"),
      key("campaign.description").text().optional().doc("what the campaign is for"),
      key("campaign.seed")
          .integer()
          .non_negative()
          .fallback(std::int64_t{1})
          .doc("seed of every random choice (design, powder)"),
      key("campaign.replicates")
          .integer()
          .range(1, 1000)
          .fallback(std::int64_t{1})
          .doc("beds poured per bed configuration, each with its own seed; replicate r of every "
               "point runs on bed r, and the surrogates see each point's mean and its noise"),
      key("campaign.scan_placement")
          .choice({"auto", "random", "fixed"})
          .fallback(std::string("auto"))
          .doc("where each replicate's scan lies on its bed: random shifts the scan rectangle "
               "by up to half a hatch in x and y per replicate; auto: random when replicates > 1"),
      key("campaign.responses")
          .text()
          .optional()
          .doc("responses kept in results.csv and campaign.h5, separated by commas; unset: all "
               "(every point's own record keeps all of them)"),
      key("campaign.threshold.response")
          .choice(response_names(vocabulary))
          .required()
          .doc("response a threshold applies to"),
      key("campaign.threshold.min")
          .unit_of_key_in("response")
          .optional()
          .doc("lowest acceptable value, in the response's unit"),
      key("campaign.threshold.max")
          .unit_of_key_in("response")
          .optional()
          .doc("highest acceptable value, in the response's unit"),
      key("design.method")
          .choice(vocabulary.design_methods)
          .fallback(std::string("lhs"))
          .doc("how design points are drawn"),
      key("design.samples")
          .integer()
          .range(1, kMaximumDesignPoints)
          .fallback(std::int64_t{8})
          .doc("number of design points (lhs, sobol)"),
      key("design.points")
          .path()
          .optional()
          .doc("CSV file of explicit points, one column per factor (list)"),
      key("design.factor.key")
          .key_name()
          .required()
          .doc("dotted name of the numeric input key that varies"),
      key("design.factor.min")
          .unit_of_key_in("key")
          .required()
          .doc("lower bound, in the unit of the factor's key"),
      key("design.factor.max")
          .unit_of_key_in("key")
          .required()
          .doc("upper bound, in the unit of the factor's key"),
      key("design.factor.scale")
          .choice({"linear", "log"})
          .fallback(std::string("linear"))
          .doc("spacing of the factor's values"),
      key("design.factor.integer")
          .flag()
          .fallback(false)
          .doc("round the factor's values to whole numbers"),
      key("surrogate.responses")
          .text()
          .optional()
          .doc("responses to fit, separated by commas; unset: every response that varies, "
               "except the derived columns and wall_time"),
      key("surrogate.model")
          .choice(vocabulary.surrogate_models)
          .fallback(std::string("auto"))
          .doc("response-surface model; auto: best by leave-one-out"),
      key("optimize.objective")
          .choice(response_names(vocabulary))
          .optional()
          .doc("response to optimise; unset: no optimisation"),
      key("optimize.sense")
          .choice({"minimize", "maximize"})
          .fallback(std::string("minimize"))
          .doc("whether the objective is minimised or maximised"),
      key("optimize.trade_off")
          .choice(response_names(vocabulary))
          .optional()
          .doc("a second goal to trade the objective against (build_rate, energy_density or a "
               "response): pareto.csv and the report's front of the best objective at each level "
               "of it; its own constraints are left out of the front and drawn on it"),
      key("optimize.trade_off_sense")
          .choice({"minimize", "maximize"})
          .fallback(std::string("maximize"))
          .doc("whether more or less of the trade-off is better"),
      key("optimize.front_points")
          .integer()
          .range(2, 200)
          .fallback(std::int64_t{9})
          .doc("levels of the trade-off at which the front's best objective is sought"),
      key("optimize.verify")
          .flag()
          .fallback(true)
          .doc("run the simulation at the optimum and compare it with the prediction"),
      key("optimize.algorithm")
          .text()
          .optional()
          .doc("NLopt global algorithm (GN_DIRECT_L, GN_ISRES, G_MLSL_LDS, ...); unset: "
               "GN_DIRECT_L, or GN_ISRES with constraints"),
      key("optimize.local_algorithm")
          .text()
          .optional()
          .doc("NLopt local algorithm of the polish (LN_BOBYQA, LN_COBYLA, ...); unset: "
               "LN_BOBYQA, or LN_COBYLA with constraints"),
      key("optimize.rounds")
          .integer()
          .range(0, kMaximumDesignPoints)
          .fallback(std::int64_t{0})
          .doc("rounds of adaptive refinement (expected improvement) before the optimum is taken"),
      key("optimize.batch")
          .integer()
          .range(1, kMaximumDesignPoints)
          .fallback(std::int64_t{1})
          .doc("points simulated per refinement round"),
      key("optimize.batch_strategy")
          .choice({"kriging-believer", "constant-liar"})
          .fallback(std::string("kriging-believer"))
          .doc("value pretended for the points already chosen in a batch"),
      key("optimize.failure_radius")
          .quantity("1")
          .range(0.0, 1.0, true)
          .fallback(0.1)
          .doc("refinement proposes no point within this distance of a failed point, measured "
               "on the design scaled to the unit cube (log-scaled factors by ratio)"),
      key("optimize.improvement_tolerance")
          .quantity("1")
          .non_negative()
          .fallback(1e-3)
          .doc("refinement stops when the best expected improvement is below this fraction of "
               "the objective's observed range"),
      key("optimize.variable.key")
          .key_name()
          .required()
          .doc("dotted name of a factor the optimisation varies"),
      key("optimize.variable.min")
          .unit_of_key_in("key")
          .optional()
          .doc("narrowed lower bound; unset: the factor's design bound"),
      key("optimize.variable.max")
          .unit_of_key_in("key")
          .optional()
          .doc("narrowed upper bound; unset: the factor's design bound"),
      key("optimize.fixed.key").key_name().required().doc("dotted name of a factor held fixed"),
      key("optimize.fixed.value")
          .unit_of_key_in("key")
          .required()
          .doc("its value, within the factor's design bounds"),
      key("optimize.constraint.response")
          .choice(response_names(vocabulary))
          .required()
          .doc("response or derived column constrained"),
      key("optimize.constraint.min")
          .unit_of_key_in("response")
          .optional()
          .doc("lower limit, in the response's unit"),
      key("optimize.constraint.max")
          .unit_of_key_in("response")
          .optional()
          .doc("upper limit, in the response's unit"),
      key("calibration.name")
          .text()
          .optional()
          .doc("name of the calibration; unset: the file name without extension"),
      key("calibration.samples")
          .integer()
          .range(3, kMaximumDesignPoints)
          .fallback(std::int64_t{12})
          .doc("simulations per process setting: a Latin hypercube over the parameters, the same "
               "at every setting"),
      key("calibration.replicates")
          .integer()
          .range(1, 1000)
          .fallback(std::int64_t{1})
          .doc("beds poured, each with its own seed; every simulation runs on each, and the "
               "surrogates see the bed-to-bed noise"),
      key("calibration.seed")
          .integer()
          .non_negative()
          .fallback(std::int64_t{1})
          .doc("seed of the design, the beds, the least-squares starts and the posterior's chains"),
      key("calibration.observations_file")
          .path()
          .optional()
          .doc("CSV of further observation rows, one per line: columns response, at, and value "
               "and uncertainty, or relative_to, ratio and ratio_uncertainty (values with units, "
               "as in [[calibration.observation]]), optionally held_out (true or false) and "
               "source"),
      key("calibration.chains")
          .integer()
          .range(1, 64)
          .fallback(std::int64_t{4})
          .doc("Markov chains of the posterior, started apart from each other"),
      key("calibration.posterior_samples")
          .integer()
          .range(100, 1e7)
          .fallback(std::int64_t{5000})
          .doc("draws kept per chain after its burn-in (as many again)"),
      key("calibration.verify")
          .flag()
          .fallback(true)
          .doc("simulate every setting at the fitted parameters and compare with each row"),
      key("calibration.parameter.key")
          .key_name()
          .required()
          .doc("dotted name of the numeric input key to fit"),
      key("calibration.parameter.min")
          .unit_of_key_in("key")
          .required()
          .doc("lower bound, in the key's unit"),
      key("calibration.parameter.max")
          .unit_of_key_in("key")
          .required()
          .doc("upper bound, in the key's unit"),
      key("calibration.parameter.prior")
          .choice({"uniform", "normal", "lognormal"})
          .fallback(std::string("uniform"))
          .doc("prior of the parameter within its bounds"),
      key("calibration.parameter.prior_mean")
          .unit_of_key_in("key")
          .optional()
          .doc("mean of a normal prior, in the key's unit"),
      key("calibration.parameter.prior_sd")
          .unit_of_key_in("key")
          .optional()
          .doc("standard deviation of a normal prior, in the key's unit"),
      key("calibration.parameter.prior_median")
          .unit_of_key_in("key")
          .optional()
          .doc("median of a log-normal prior, in the key's unit"),
      key("calibration.parameter.prior_log_sd")
          .quantity("1")
          .positive()
          .optional()
          .doc("standard deviation of the logarithm under a log-normal prior"),
      key("calibration.observation.response")
          .choice(response_names(vocabulary))
          .required()
          .doc("the response measured"),
      key("calibration.observation.at")
          .text()
          .required()
          .doc("the process setting, as comma-separated assignments of numeric keys: "
               "\"laser.power = 300 W, laser.speed = 800 mm/s\""),
      key("calibration.observation.value")
          .unit_of_key_in("response")
          .optional()
          .doc("the measured value, in the response's unit"),
      key("calibration.observation.uncertainty")
          .unit_of_key_in("response")
          .optional()
          .doc("its standard uncertainty, in the response's unit"),
      key("calibration.observation.relative_to")
          .text()
          .optional()
          .doc("for a ratio: the assignments that turn `at` into the reference setting "
               "(\"laser.speed = 800 mm/s\"); the row is then the response at `at` over the "
               "response there"),
      key("calibration.observation.ratio")
          .quantity("1")
          .positive()
          .optional()
          .doc("the measured ratio (with relative_to)"),
      key("calibration.observation.ratio_uncertainty")
          .quantity("1")
          .positive()
          .optional()
          .doc("its standard uncertainty (with relative_to)"),
      key("calibration.observation.held_out")
          .flag()
          .fallback(false)
          .doc("leave the row out of the fit, to see how well the fitted model predicts it"),
      key("calibration.observation.source")
          .text()
          .optional()
          .doc("where the value comes from (a paper's figure, a thermocouple log)"),
      key("report.html").flag().fallback(true).doc("write report.html"),
      key("report.plots").flag().fallback(true).doc("draw the plots (needs gnuplot)"),
      key("report.paraview")
          .flag()
          .fallback(true)
          .doc("write ParaView files of the verification run"),
  };
}

/// `added` inserted in `keys` right after the key named `after`.
void insert_after(std::vector<KeySpec>& keys, std::string_view after,
                  const std::vector<KeySpec>& added) {
  const auto at =
      std::find_if(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.name == after; });
  if (at == keys.end()) throw std::logic_error("no key " + std::string(after) + " to follow");
  keys.insert(std::next(at), added.begin(), added.end());
}

std::vector<KeySpec> all_keys(const Vocabulary& vocabulary) {
  std::vector<KeySpec> keys;
  for (auto part : {material_keys(), powder_keys(), bed_keys(), laser_keys(), contact_keys(),
                    thermal_keys(), atmosphere_keys(), time_and_output_keys(), stage_keys(),
                    wall_keys(), campaign_keys(vocabulary)}) {
    keys.insert(keys.end(), part.begin(), part.end());
  }
  // The methods' own options, declared with the methods, beside the key that chooses them.
  insert_after(keys, "design.samples", vocabulary.design_options);
  insert_after(keys, "surrogate.model", vocabulary.surrogate_options);
  return keys;
}

}  // namespace

Schema input_schema(const Vocabulary& vocabulary) {
  return Schema(sections(), all_keys(vocabulary), vocabulary.responses);
}

}  // namespace dmls::config
