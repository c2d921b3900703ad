#include "consistency.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <vector>

#include "config/assignments.hpp"
#include "config/material_presets.hpp"
#include "config/name_list.hpp"
#include "config/smallest_particle.hpp"

namespace dmls::config {

namespace {

class Rules {
 public:
  explicit Rules(const Config& config) : config_(config) {}

  /// Reports `message` at `key` (or at `other` when only that one came from the file).
  void fail(const std::string& key, const std::string& other, std::string message) {
    const Setting* setting = config_.find(key);
    const Setting* alternative = other.empty() ? nullptr : config_.find(other);
    // A key a design point sets (Origin::design) is the one to name: its factor's entry locates it.
    const bool from_input = setting != nullptr &&
                            (setting->origin == Origin::file || setting->origin == Origin::design);
    if (!from_input && alternative != nullptr && alternative->origin == Origin::file) {
      setting = alternative;
    }
    Location where{config_.source_file(), 0, 0};
    if (setting != nullptr && setting->origin == Origin::file) where = setting->where;
    problems_.push_back({where, setting ? setting->name : key, std::move(message)});
  }

  void require_below(const std::string& low, const std::string& high) {
    if (!config_.has_value(low) || !config_.has_value(high)) return;
    const double a = config_.real(low);
    const double b = config_.real(high);
    if (a < b) return;
    fail(high, low,
         fmt::format("{} must be larger than {} ({})", config_.shown(high, b), low,
                     config_.shown(low, a)));
  }

  /// "0.6 mm x 0.6 mm": lengths along the bed's two sides, both in the unit of the side the file
  /// wrote (the length's when it wrote both).
  std::string bed_size(double along_length, double along_width) const {
    const bool width_only =
        config_.find("bed.length")->written.empty() && !config_.find("bed.width")->written.empty();
    const char* unit_of = width_only ? "bed.width" : "bed.length";
    const bool neither = !width_only && config_.find("bed.length")->written.empty();
    return fmt::format("{} x {}", config_.shown(unit_of, along_length),
                       config_.shown(neither ? "bed.width" : unit_of, along_width));
  }

  void require_when(const std::string& selector, const std::string& word,
                    const std::vector<std::string>& keys) {
    if (config_.text(selector) != word) return;
    for (const std::string& key : keys) {
      if (!config_.has_value(key)) {
        fail(selector, "", fmt::format("'{}' needs {} to be set", word, key));
      }
    }
  }

  void powder() {
    require_when("powder.distribution", "normal", {"powder.diameter_sd"});
    require_when("powder.distribution", "lognormal", {"powder.log_sd"});
    require_when("powder.distribution", "table",
                 {"powder.table_diameters", "powder.table_mass_fractions"});
    require_below("powder.diameter_min", "powder.diameter_max");
    if (config_.text("powder.distribution") != "table" ||
        !config_.has_value("powder.table_diameters") ||
        !config_.has_value("powder.table_mass_fractions")) {
      return;
    }
    const auto& diameters = config_.real_list("powder.table_diameters");
    const auto& fractions = config_.real_list("powder.table_mass_fractions");
    if (diameters.size() != fractions.size()) {
      fail("powder.table_mass_fractions", "",
           fmt::format("has {} entries but powder.table_diameters has {}", fractions.size(),
                       diameters.size()));
    }
    const double sum = std::accumulate(fractions.begin(), fractions.end(), 0.0);
    if (std::abs(sum - 1.0) > 1e-6) {
      fail("powder.table_mass_fractions", "", fmt::format("sum to {:.8g}, not 1", sum));
    }
  }

  void bed_and_laser() {
    const double length = config_.real("bed.length");
    const double width = config_.real("bed.width");
    const double spot = config_.real("laser.spot_diameter");
    if (spot > std::min(length, width)) {
      fail("laser.spot_diameter", "bed.width",
           fmt::format("the spot ({}) is larger than the bed ({})",
                       config_.shown("laser.spot_diameter", spot), bed_size(length, width)));
    }
    require_when("laser.source", "ring", {"laser.ring_inner_diameter"});
    if (config_.text("laser.source") == "ring") {
      require_below("laser.ring_inner_diameter", "laser.spot_diameter");
    }
    const double margin = config_.real("laser.margin");
    if (2 * margin >= std::min(length, width)) {
      fail("laser.margin", "bed.width",
           fmt::format("a margin of {} leaves no scan area on a {} bed",
                       config_.shown("laser.margin", margin), bed_size(length, width)));
    }
    for (const auto& [shift, side] :
         {std::pair{"laser.shift_x", "bed.length"}, std::pair{"laser.shift_y", "bed.width"}}) {
      if (std::abs(config_.real(shift)) > margin) {
        fail(shift, "laser.margin",
             fmt::format("a shift of {} moves the scan rectangle past the margin ({}) off the "
                         "bed's {}",
                         config_.shown(shift, config_.real(shift)),
                         config_.shown("laser.margin", margin), side));
      }
    }
    require_below("bed.layer_thickness", "bed.height");
    const double layers = static_cast<double>(config_.integer("bed.layers"));
    if (layers * config_.real("bed.layer_thickness") > config_.real("bed.height") * (1 + 1e-12)) {
      fail("bed.layers", "bed.height",
           fmt::format("{} layers of {} do not fit below the side walls ({} high)", layers,
                       config_.shown("bed.layer_thickness", config_.real("bed.layer_thickness")),
                       config_.shown("bed.height", config_.real("bed.height"))));
    }
  }

  /// A layer thinner than the smallest particle the powder can hold is swept off whole by the
  /// recoat (a layer thinner than only the largest is legitimate and warned about when it runs).
  void layer_holds_powder() {
    if (!recoats()) return;
    const std::optional<SmallestParticle> smallest = smallest_particle(config_);
    if (!smallest || !smallest->bound) return;
    const double layer = config_.real("bed.layer_thickness");
    if (layer >= *smallest->bound) return;
    fail("bed.layer_thickness", smallest->bound_key,
         fmt::format("the layer ({}) is thinner than the smallest particle ({} = {}): the recoat "
                     "would sweep every particle off",
                     config_.shown("bed.layer_thickness", layer), smallest->bound_key,
                     config_.shown(smallest->bound_key, *smallest->bound)));
  }

  /// Whether the cycle has a recoat (the default cycle has).
  bool recoats() const { return has_stage("recoat"); }

  /// Whether the cycle has a stage of `type` (the default cycle has one of each).
  bool has_stage(const std::string& type) const {
    if (config_.entries("stage") == 0) return true;
    for (std::size_t i = 1; i <= config_.entries("stage"); ++i) {
      const std::string key = entry_key("stage", i, "type");
      if (config_.has_value(key) && config_.text(key) == type) return true;
    }
    return false;
  }

  /// The scan lines of a run are bounded (kMaximumScanLines) over the design's box: a hatch of
  /// 1e-14 m made `check` build a scan path of 1e11 lines (16 GB in 100 s), and one of 1e-300 m
  /// a line count beyond any integer.
  void scan_lines() {
    if (!has_stage("laser")) return;
    const auto factors = factor_bounds();
    const auto extreme = [&](const std::string& key, bool largest) {
      const auto factor = factors.find(key);
      if (factor == factors.end()) return config_.real(key);
      return largest ? factor->second.second : factor->second.first;
    };
    const double margin = extreme("laser.margin", false);
    const double length = extreme("bed.length", true) - 2 * margin;
    const double width = extreme("bed.width", true) - 2 * margin;
    if (!(length > 0 && width > 0)) return;  // no scan area: refused with laser.margin
    const double hatch = extreme("laser.hatch", false);
    const auto layers_factor = factors.find("bed.layers");
    const double layers = layers_factor != factors.end()
                              ? layers_factor->second.second
                              : static_cast<double>(config_.integer("bed.layers"));
    // Across the lines the area is at most its diagonal wide, at any hatch angle.
    const double per_layer = std::max(1.0, std::hypot(length, width) / hatch);
    if (per_layer * layers <= kMaximumScanLines) return;
    std::string key = "laser.hatch";
    for (std::size_t i = 1; i <= config_.entries("design.factor"); ++i) {
      const std::string named = entry_key("design.factor", i, "key");
      if (config_.has_value(named) && config_.text(named) == "laser.hatch") {
        key = entry_key("design.factor", i, "min");
      }
    }
    fail(key, "bed.layers",
         fmt::format("a hatch of {} makes up to {:.3g} scan lines per layer on the {} scan area, "
                     "{:.3g} in {:.0f} layer(s): more than the {:.0f} a run may scan",
                     config_.shown(key, hatch), per_layer, bed_size(length, width),
                     per_layer * layers, layers, kMaximumScanLines));
  }

  void same_length(const std::string& first, const std::string& second) {
    if (config_.has_value(first) != config_.has_value(second)) {
      fail(config_.has_value(first) ? first : second, "",
           fmt::format("{} and {} go together", first, second));
      return;
    }
    if (!config_.has_value(first)) return;
    const auto& a = config_.real_list(first);
    const auto& b = config_.real_list(second);
    if (a.size() != b.size() || a.empty()) {
      fail(second, first, fmt::format("has {} entries but {} has {}", b.size(), first, a.size()));
    }
    for (std::size_t k = 1; k < a.size(); ++k) {
      if (!(a[k] > a[k - 1])) {
        fail(first, "", "temperatures must increase strictly");
        return;
      }
    }
  }

  /// A heat path that could carry nothing is a mistake, not a choice: radiation from a surface
  /// of emissivity 0, or a gas set for a run whose paths leave it out.
  void heat_paths() {
    const std::vector<std::string>& paths = config_.word_list("thermal.paths");
    const auto chosen = [&](const char* name) {
      return std::find(paths.begin(), paths.end(), name) != paths.end();
    };
    if (chosen("radiation") && config_.has_value("material.emissivity") &&
        !(config_.real("material.emissivity") > 0.0)) {
      fail("material.emissivity", "thermal.paths",
           "is 0, so the radiation heat path in thermal.paths would carry nothing");
    }
    if (!chosen("gas") && config_.text("atmosphere.gas") != "vacuum") {
      fail("atmosphere.gas", "thermal.paths",
           fmt::format("'{}' fills the pores, but thermal.paths leaves out \"gas\"; add it or set "
                       "atmosphere.gas = \"vacuum\"",
                       config_.text("atmosphere.gas")));
    }
  }

  /// The area correction rescales a Hertz overlap by (Y*_soft / Y*_true)^(2/3), the ratio of two
  /// Hertz overlaps under one load; a Hooke spring's overlap under that load is another.
  void contact_model() {
    if (config_.text("contact.normal") == "hooke" && config_.flag("thermal.area_correction")) {
      fail("thermal.area_correction", "contact.normal",
           "thermal.area_correction (on unless set false) rescales a Hertz overlap to the true "
           "modulus, but contact.normal = \"hooke\" makes linear-spring overlaps; set "
           "thermal.area_correction = false (the contact area then follows the spring's overlap) "
           "or contact.normal = \"hertz\"");
    }
  }

  /// With material.temperature_dependent on, each property has a table: the file's or the
  /// preset's (the loader fills the preset's; a preset without one leaves the keys unset).
  void temperature_tables() {
    if (!config_.flag("material.temperature_dependent")) return;
    const std::string& preset = config_.text("material.preset");
    std::vector<std::string> with_tables;
    for (const MaterialPreset& candidate : material_presets()) {
      if (!candidate.tables.empty()) with_tables.push_back(candidate.name);
    }
    for (const std::string& property : tabulated_properties()) {
      const std::string temperatures = fmt::format("material.{}_table_temperatures", property);
      const std::string values = fmt::format("material.{}_table_values", property);
      if (config_.has_value(temperatures) || config_.has_value(values)) continue;
      std::string noun = property;
      std::replace(noun.begin(), noun.end(), '_', ' ');
      fail("material.temperature_dependent", "",
           fmt::format("preset {} has no {} table (docs/materials.md): set {} and {}, choose a "
                       "preset that has one ({}), or set temperature_dependent = false",
                       preset, noun, temperatures, values, fmt::join(with_tables, ", ")));
    }
  }

  /// A laser, hold or cool stage needs powder: a deposit before it, or particles from
  /// powder.file.
  void stages() {
    if (config_.has_value("powder.file")) return;
    for (std::size_t i = 1; i <= config_.entries("stage"); ++i) {
      const std::string type = entry_key("stage", i, "type");
      if (!config_.has_value(type)) return;
      if (config_.text(type) == "deposit") return;
      if (config_.text(type) == "laser" || config_.text(type) == "hold" ||
          config_.text(type) == "cool") {
        fail(type, "",
             fmt::format("stage {} ({}) has no powder to work on: no deposit stage comes before "
                         "it and powder.file is not set",
                         i, config_.text(type)));
        return;
      }
    }
  }

  /// A campaign pours its beds with campaign.seed (replicate r with a seed drawn from it), a
  /// calibration with calibration.seed: a powder.seed in their files would be ignored.
  void seeded_beds() {
    const Setting* seed = config_.find("powder.seed");
    if (seed != nullptr && seed->origin == Origin::file) {
      const char* section = config_.is_campaign() ? "campaign" : "calibration";
      fail("powder.seed", "",
           fmt::format("a {0}'s beds take their seeds from {0}.seed (each replicate its own); "
                       "set that instead",
                       section));
    }
  }

  void design() {
    // The store is out/<campaign.name>: a name must stay one folder below the output root.
    if (const auto name = config_.optional_text("campaign.name")) {
      const bool plain = !name->empty() && name->front() != '.' &&
                         std::all_of(name->begin(), name->end(), [](unsigned char ch) {
                           return std::isalnum(ch) || ch == '-' || ch == '_' || ch == '.';
                         });
      if (!plain) {
        fail("campaign.name", "",
             fmt::format("'{}' is not a plain folder name: use letters, digits, '-', '_' and "
                         "'.' (not first), so that the store stays inside the output folder",
                         *name));
      }
    }
    std::set<std::string> names;
    for (std::size_t i = 1; i <= config_.entries("design.factor"); ++i) {
      const std::string key = entry_key("design.factor", i, "key");
      require_below(entry_key("design.factor", i, "min"), entry_key("design.factor", i, "max"));
      if (!config_.has_value(key)) continue;
      if (!names.insert(config_.text(key)).second) {
        fail(key, "", fmt::format("'{}' is already a factor", config_.text(key)));
      }
      const bool log_scale = config_.text(entry_key("design.factor", i, "scale")) == "log";
      const std::string min = entry_key("design.factor", i, "min");
      if (log_scale && config_.has_value(min) && config_.real(min) <= 0) {
        fail(min, "", "a log-scale factor needs a positive lower bound");
      }
    }
  }

  /// The design bounds of each factor, by key.
  std::map<std::string, std::pair<double, double>> factor_bounds() const {
    std::map<std::string, std::pair<double, double>> bounds;
    for (std::size_t i = 1; i <= config_.entries("design.factor"); ++i) {
      const std::string key = entry_key("design.factor", i, "key");
      const std::string min = entry_key("design.factor", i, "min");
      const std::string max = entry_key("design.factor", i, "max");
      if (!config_.has_value(key) || !config_.has_value(min) || !config_.has_value(max)) continue;
      bounds[config_.text(key)] = {config_.real(min), config_.real(max)};
    }
    return bounds;
  }

  static std::string listed(const std::map<std::string, std::pair<double, double>>& factors) {
    std::string names;
    for (const auto& [name, bounds] : factors) names += (names.empty() ? "" : ", ") + name;
    return names;
  }

  /// `entry_key` names a factor of the design; returns it, or empty after reporting.
  std::string factor_named(const std::string& entry,
                           const std::map<std::string, std::pair<double, double>>& factors) {
    if (!config_.has_value(entry)) return {};
    const std::string& name = config_.text(entry);
    if (factors.count(name)) return name;
    fail(entry, "",
         fmt::format("'{}' is not a factor of the design; the factors are {}", name,
                     listed(factors)));
    return {};
  }

  void within_design(const std::string& key, const std::pair<double, double>& bounds) {
    if (!config_.has_value(key)) return;
    const double value = config_.real(key);
    if (value < bounds.first || value > bounds.second) {
      fail(key, "",
           fmt::format("{:.6g} lies outside the factor's design range [{:.6g}, {:.6g}], where "
                       "the surrogate would extrapolate",
                       value, bounds.first, bounds.second));
    }
  }

  /// The names of a comma-separated response list at `key`, each a known response.
  std::vector<std::string> response_list(const std::string& key) {
    const auto list = config_.optional_text(key);
    if (!list) return {};
    const KeySpec* objective = config_.schema().find_key("optimize.objective");
    std::vector<std::string> known;
    for (const std::string& name : name_list(*list)) {
      if (std::find(objective->choices.begin(), objective->choices.end(), name) !=
          objective->choices.end()) {
        known.push_back(name);
        continue;
      }
      const std::string hint = nearest_name(name, objective->choices);
      fail(key, "",
           fmt::format("'{}' is not a response{}; the responses are listed in docs/responses.md",
                       name, hint.empty() ? "" : fmt::format(" (did you mean {}?)", hint)));
    }
    return known;
  }

  /// Limits of each [[campaign.threshold]] are given and ordered.
  void thresholds() {
    for (std::size_t i = 1; i <= config_.entries("campaign.threshold"); ++i) {
      const std::string min = entry_key("campaign.threshold", i, "min");
      const std::string max = entry_key("campaign.threshold", i, "max");
      if (!config_.has_value(min) && !config_.has_value(max)) {
        fail(entry_key("campaign.threshold", i, "response"), "",
             "a threshold needs a min, a max or both");
      }
      require_below(min, max);
    }
  }

  /// What the campaign fits, optimises or checks must be among the responses it keeps.
  void kept_responses() {
    const std::vector<std::string> kept = response_list("campaign.responses");
    const std::vector<std::string> fitted = response_list("surrogate.responses");
    if (!config_.has_value("campaign.responses")) return;
    const auto require_kept = [&](const std::string& name, const std::string& key) {
      if (std::find(kept.begin(), kept.end(), name) != kept.end()) return;
      fail(key, "campaign.responses",
           fmt::format("'{}' is not among campaign.responses; keep it there too", name));
    };
    for (const std::string& name : fitted) require_kept(name, "surrogate.responses");
    for (const char* goal : {"optimize.objective", "optimize.trade_off"}) {
      if (config_.has_value(goal)) require_kept(config_.text(goal), goal);
    }
    for (const char* array : {"optimize.constraint", "campaign.threshold"}) {
      for (std::size_t i = 1; i <= config_.entries(array); ++i) {
        const std::string key = entry_key(array, i, "response");
        require_kept(config_.text(key), key);
      }
    }
  }

  /// Every [optimize] entry names a factor, once; limits are ordered and inside the design.
  void optimize() {
    const auto factors = factor_bounds();
    std::set<std::string> varied, fixed;
    for (std::size_t i = 1; i <= config_.entries("optimize.variable"); ++i) {
      const std::string name = factor_named(entry_key("optimize.variable", i, "key"), factors);
      if (name.empty()) continue;
      if (!varied.insert(name).second) {
        fail(entry_key("optimize.variable", i, "key"), "",
             fmt::format("'{}' is already a variable", name));
      }
      within_design(entry_key("optimize.variable", i, "min"), factors.at(name));
      within_design(entry_key("optimize.variable", i, "max"), factors.at(name));
      require_below(entry_key("optimize.variable", i, "min"),
                    entry_key("optimize.variable", i, "max"));
    }
    for (std::size_t i = 1; i <= config_.entries("optimize.fixed"); ++i) {
      const std::string key = entry_key("optimize.fixed", i, "key");
      const std::string name = factor_named(key, factors);
      if (name.empty()) continue;
      if (varied.count(name) || !fixed.insert(name).second) {
        fail(key, "",
             fmt::format("'{}' is already {}; fix it once, or vary it", name,
                         varied.count(name) ? "a variable" : "fixed"));
      }
      within_design(entry_key("optimize.fixed", i, "value"), factors.at(name));
    }
    if (!varied.empty()) {
      for (const auto& [name, bounds] : factors) {
        if (varied.count(name) || fixed.count(name)) continue;
        fail(
            entry_key("optimize.variable", 1, "key"), "",
            fmt::format("factor '{}' is neither a variable nor fixed; add an [[optimize.variable]] "
                        "or an [[optimize.fixed]] for it",
                        name));
      }
    } else if (!factors.empty() && fixed.size() == factors.size()) {
      fail(entry_key("optimize.fixed", 1, "key"), "",
           "every factor is fixed: nothing is left to optimise");
    }
    for (std::size_t i = 1; i <= config_.entries("optimize.constraint"); ++i) {
      const std::string min = entry_key("optimize.constraint", i, "min");
      const std::string max = entry_key("optimize.constraint", i, "max");
      if (!config_.has_value(min) && !config_.has_value(max)) {
        fail(entry_key("optimize.constraint", i, "response"), "",
             "a constraint needs a min, a max or both");
      }
      require_below(min, max);
    }
    const bool has_terms = config_.entries("optimize.variable") +
                               config_.entries("optimize.fixed") +
                               config_.entries("optimize.constraint") >
                           0;
    if (!config_.has_value("optimize.objective") &&
        (has_terms || config_.integer("optimize.rounds") > 0)) {
      fail("optimize.rounds", "optimize.constraint[1].response",
           "[optimize] needs an objective (a response to minimise or maximise)");
    }
    if (config_.has_value("optimize.trade_off")) {
      if (!config_.has_value("optimize.objective")) {
        fail("optimize.trade_off", "", "a trade-off needs an objective to trade against");
      } else if (config_.text("optimize.trade_off") == config_.text("optimize.objective")) {
        fail("optimize.trade_off", "optimize.objective",
             "the trade-off is the objective itself; name a second goal");
      }
    }
  }

  /// A calibration file: the simulation input plus [calibration]; calibrate makes the design
  /// itself, so the file holds no campaign section.
  void calibration() {
    for (const Setting& s : config_.settings()) {
      const Section* section = config_.schema().find_section(s.spec->section());
      if (s.origin == Origin::file && section != nullptr && section->campaign_only) {
        fail(s.name, "",
             "a calibration file holds no campaign sections ([campaign], [design], "
             "[surrogate], [optimize], [report]): `dmls-study calibrate` makes its own design "
             "over the parameters; calibration.samples and calibration.replicates size it");
        return;
      }
    }
    std::set<std::string> parameters;
    for (std::size_t i = 1; i <= config_.entries("calibration.parameter"); ++i) {
      const auto key = [&](const char* leaf) {
        return entry_key("calibration.parameter", i, leaf);
      };
      if (!config_.has_value(key("key"))) continue;
      const std::string& name = config_.text(key("key"));
      if (!parameters.insert(name).second) {
        fail(key("key"), "", fmt::format("'{}' is already a parameter", name));
      }
      require_below(key("min"), key("max"));
      prior(i);
    }
    if (parameters.empty()) {
      fail("calibration.samples", "",
           "a calibration needs at least one [[calibration.parameter]] to fit");
    }
    std::size_t usable = 0, fitted = 0;
    for (std::size_t i = 1; i <= config_.entries("calibration.observation"); ++i) {
      if (!observation(i, parameters)) continue;
      ++usable;
      if (!config_.flag(entry_key("calibration.observation", i, "held_out"))) ++fitted;
    }
    if (usable > 0 && fitted == 0) {
      fail(entry_key("calibration.observation", 1, "held_out"), "",
           "every observation is held out: nothing is left to fit the parameters to");
    } else if (config_.entries("calibration.observation") == 0 &&
               !config_.has_value("calibration.observations_file")) {
      fail("calibration.samples", "",
           "a calibration needs at least one [[calibration.observation]] to fit to");
    }
  }

  /// A normal prior needs its mean and sd, a log-normal one its median and log sd (and positive
  /// bounds); a key of another prior's is an error.
  void prior(std::size_t i) {
    const auto key = [&](const char* leaf) { return entry_key("calibration.parameter", i, leaf); };
    const std::string& kind = config_.text(key("prior"));
    const std::vector<std::pair<std::string, std::vector<const char*>>> needs = {
        {"normal", {"prior_mean", "prior_sd"}}, {"lognormal", {"prior_median", "prior_log_sd"}}};
    for (const auto& [word, leaves] : needs) {
      for (const char* leaf : leaves) {
        if (kind == word && !config_.has_value(key(leaf))) {
          fail(key("prior"), "", fmt::format("a {} prior needs {} to be set", word, key(leaf)));
        } else if (kind != word && config_.has_value(key(leaf))) {
          fail(key(leaf), "",
               fmt::format("{} belongs to a {} prior; this one is {}", leaf, word, kind));
        }
      }
    }
    if (kind == "normal" && config_.has_value(key("prior_sd")) &&
        !(config_.real(key("prior_sd")) > 0.0)) {
      fail(key("prior_sd"), "", "the prior's standard deviation must be positive");
    }
    if (kind == "lognormal" && config_.has_value(key("min")) && !(config_.real(key("min")) > 0.0)) {
      fail(key("min"), key("prior"), "a log-normal prior needs a positive lower bound");
    }
  }

  /// One observation: a value with its uncertainty, or a ratio to another setting; its settings
  /// parse and name no parameter. Returns whether it is usable.
  bool observation(std::size_t i, const std::set<std::string>& parameters) {
    const auto key = [&](const char* leaf) {
      return entry_key("calibration.observation", i, leaf);
    };
    bool usable = true;
    for (const char* setting : {"at", "relative_to"}) {
      if (!config_.has_value(key(setting))) continue;
      try {
        for (const Assignment& a :
             parse_assignments(config_.text(key(setting)), config_.schema())) {
          if (parameters.count(a.key)) {
            fail(key(setting), "",
                 fmt::format("{} is a parameter being fitted; a setting cannot fix it", a.key));
            usable = false;
          }
        }
      } catch (const std::invalid_argument& problem) {
        fail(key(setting), "", problem.what());
        usable = false;
      }
    }
    const bool ratio = config_.has_value(key("relative_to"));
    const std::vector<std::string> own =
        ratio ? std::vector<std::string>{key("ratio"), key("ratio_uncertainty")}
              : std::vector<std::string>{key("value"), key("uncertainty")};
    const std::vector<std::string> other =
        ratio ? std::vector<std::string>{key("value"), key("uncertainty")}
              : std::vector<std::string>{key("ratio"), key("ratio_uncertainty")};
    for (const std::string& k : own) {
      if (!config_.has_value(k)) {
        fail(key("response"), "",
             fmt::format("{} needs {}", ratio ? "a ratio (relative_to)" : "an observed value", k));
        usable = false;
      }
    }
    for (const std::string& k : other) {
      if (config_.has_value(k)) {
        fail(k, "",
             ratio ? "a ratio row (relative_to) gives ratio and ratio_uncertainty, not a value"
                   : "ratio and ratio_uncertainty need relative_to, the reference setting");
        usable = false;
      }
    }
    if (!ratio && config_.has_value(key("uncertainty")) &&
        !(config_.real(key("uncertainty")) > 0.0)) {
      fail(key("uncertainty"), "", "the standard uncertainty must be positive");
      usable = false;
    }
    return usable;
  }

  std::vector<Diagnostic> run() {
    require_below("material.solidus", "material.liquidus");
    require_below("material.liquidus", "material.boiling_point");
    powder();
    bed_and_laser();
    layer_holds_powder();
    scan_lines();
    same_length("material.conductivity_table_temperatures", "material.conductivity_table_values");
    same_length("material.heat_capacity_table_temperatures", "material.heat_capacity_table_values");
    temperature_tables();
    stages();
    heat_paths();
    contact_model();
    if (config_.is_calibration()) calibration();
    if (config_.is_campaign() || config_.is_calibration()) seeded_beds();
    if (config_.is_campaign()) {
      design();
      optimize();
      thresholds();
      kept_responses();
    }
    return std::move(problems_);
  }

 private:
  const Config& config_;
  std::vector<Diagnostic> problems_;
};

}  // namespace

std::vector<Diagnostic> check_consistency(const Config& config) {
  return Rules(config).run();
}

}  // namespace dmls::config
