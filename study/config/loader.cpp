#include "loader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "config/input_file.hpp"
#include "consistency.hpp"
#include "material_presets.hpp"
#include "units.hpp"

namespace dmls::config {

namespace {

std::string kind_noun(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::string expected_noun(const KeySpec& spec) {
  switch (spec.kind) {
    case Kind::real:
      return spec.unit == "1" ? "a number"
                              : fmt::format(
                                    "a quantity (a number in {} or a string "
                                    "with a unit, such as \"{}\")",
                                    spec.unit, "1.5 " + spec.unit);
    case Kind::integer:
      return "a whole number";
    case Kind::flag:
      return "true or false";
    case Kind::text:
      return "a string";
    case Kind::choice:
      return fmt::format("one of {}", fmt::join(spec.choices, ", "));
    case Kind::real_list:
      return fmt::format("a list of quantities in {}", spec.unit);
    case Kind::choice_list:
      return fmt::format("a list of words from {}", fmt::join(spec.choices, ", "));
    case Kind::path:
      return "a file path (string)";
    case Kind::key_name:
      return "the dotted name of a numeric input key (string)";
  }
  return "a value";
}

/// A value of the wrong type or outside its range; the caller adds the location.
class BadValue : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Turns one TOML file into settings. Collects problems instead of stopping at the first.
class Resolver {
 public:
  Resolver(const Schema& schema, std::filesystem::path file)
      : schema_(schema), file_(std::move(file)) {}

  Config resolve(const toml::table& root) {
    root_location_ = {file_.string(), 0, 0};
    walk_table(root, "");
    is_campaign_ =
        std::any_of(schema_.sections().begin(), schema_.sections().end(),
                    [&](const Section& s) { return s.campaign_only && seen_.count(s.name); });
    is_calibration_ =
        std::any_of(schema_.sections().begin(), schema_.sections().end(),
                    [&](const Section& s) { return s.calibration_only && seen_.count(s.name); });
    fill_missing();
    sort_in_schema_order();
    if (diagnostics_.empty()) {
      Config config(file_.string(), std::move(settings_), schema_);
      std::vector<Diagnostic> problems = check_consistency(config);
      if (!problems.empty()) throw InputError(std::move(problems));
      return config;
    }
    throw InputError(std::move(diagnostics_));
  }

 private:
  Location where(const toml::node& node) const {
    const toml::source_region& region = node.source();
    return {file_.string(), region.begin.line, region.begin.column};
  }

  void error(Location location, std::string key, std::string message) {
    diagnostics_.push_back({std::move(location), std::move(key), std::move(message)});
  }

  static std::string join(std::string_view prefix, std::string_view name) {
    return prefix.empty() ? std::string(name) : fmt::format("{}.{}", prefix, name);
  }

  void walk_table(const toml::table& table, const std::string& prefix) {
    for (const auto& [raw_name, node] : table) {
      const std::string name = join(prefix, raw_name.str());
      const Section* section = schema_.find_section(name);
      if (section != nullptr) {
        if (set_twice(name, where(raw_name))) continue;
        seen_.insert(name);
        if (section->is_table_array) {
          walk_table_array(*section, node);
        } else if (const toml::table* inner = node.as_table()) {
          table_locations_[name] = where(*inner);
          walk_table(*inner, name);
        } else {
          error(where(node), name, fmt::format("is a section; write it as a table [{}]", name));
        }
      } else if (const KeySpec* spec = schema_.find_key(name);
                 spec != nullptr && !schema_.find_section(spec->section())->is_table_array) {
        read_key(*spec, name, node, nullptr);
      } else {
        unknown(name, raw_name, prefix.empty() ? "section" : "key");
      }
    }
  }

  Location where(const toml::key& key) const {
    return {file_.string(), key.source().begin.line, key.source().begin.column};
  }

  void unknown(const std::string& name, const toml::key& node, std::string_view what) {
    std::string hint = schema_.nearest(name);
    if (hint.empty()) {  // right key, wrong section: "[laser] diameter" -> powder.diameter
      const std::string leaf = name.substr(name.rfind('.') + 1);
      for (const KeySpec& key : schema_.keys()) {
        if (key.leaf() == leaf && !schema_.find_section(key.section())->is_table_array) {
          hint = key.name;
          break;
        }
      }
    }
    error(where(node), name,
          hint.empty() ? fmt::format("unknown {}", what)
                       : fmt::format("unknown {}; did you mean {}?", what, hint));
  }

  void walk_table_array(const Section& section, const toml::node& node) {
    const toml::array* entries = node.as_array();
    if (entries == nullptr || !entries->is_array_of_tables()) {
      error(where(node), section.name,
            fmt::format("must be an array of tables, written [[{}]]", section.name));
      return;
    }
    std::size_t index = 0;
    for (const toml::node& entry : *entries) {
      ++index;
      walk_entry(section, index, *entry.as_table());
    }
    table_array_sizes_[section.name] = index;
  }

  void walk_entry(const Section& section, std::size_t index, const toml::table& entry) {
    std::string variant;
    if (!section.discriminator.empty()) {
      const toml::node* discriminator = entry.get(section.discriminator);
      const std::string name = entry_key(section.name, index, section.discriminator);
      const KeySpec& spec = *schema_.find_key(join(section.name, section.discriminator));
      if (discriminator == nullptr) {
        error(where(entry), name,
              fmt::format("missing; say which {} this is ({})", section.name,
                          fmt::join(spec.choices, ", ")));
        return;
      }
      if (!read_key(spec, name, *discriminator, &entry)) return;
      variant = std::get<std::string>(*settings_.back().value);
    }
    entry_variants_[fmt::format("{}[{}]", section.name, index)] = variant;
    table_locations_[fmt::format("{}[{}]", section.name, index)] = where(entry);
    for (const auto& [raw_name, node] : entry) {
      if (raw_name.str() == section.discriminator) continue;
      const std::string spec_name = join(section.name, raw_name.str());
      const std::string name = entry_key(section.name, index, raw_name.str());
      const KeySpec* spec = schema_.find_key(spec_name);
      if (spec == nullptr) {
        std::vector<std::string> leaves;
        for (const KeySpec* key : schema_.keys_of(section.name)) leaves.push_back(key->leaf());
        const std::string hint = schema_.nearest(raw_name.str(), leaves);
        error(where(raw_name), name,
              hint.empty() ? "unknown key" : fmt::format("unknown key; did you mean {}?", hint));
      } else if (!applies(*spec, variant)) {
        error(where(raw_name), name,
              fmt::format("is not a key of a '{}' {} (it belongs to {})", variant, section.name,
                          fmt::join(spec->only_for, ", ")));
      } else {
        read_key(*spec, name, node, &entry);
      }
    }
  }

  static bool applies(const KeySpec& spec, const std::string& variant) {
    return spec.only_for.empty() ||
           std::find(spec.only_for.begin(), spec.only_for.end(), variant) != spec.only_for.end();
  }

  /// Reports `name` when the file has set it already: a dotted name in quotes is one TOML key,
  /// so TOML lets "laser.power" = 1 stand beside [laser] power = 2.
  bool set_twice(const std::string& name, const Location& location) {
    const auto [first, added] = written_.emplace(name, location);
    if (added) return false;
    error(location, name, fmt::format("is set twice (also at line {})", first->second.line));
    return true;
  }

  /// Parses one value; on success appends a setting and returns true.
  bool read_key(const KeySpec& spec, const std::string& name, const toml::node& node,
                const toml::table* entry) {
    if (set_twice(name, where(node))) return false;
    Setting setting{name, &spec, std::nullopt, Origin::file, where(node), "", "", spec.unit, ""};
    try {
      setting.value = parse_value(spec, node, entry, setting.written);
    } catch (const UnitError& problem) {
      error(where(node), name, problem.what());
    } catch (const BadValue& problem) {
      error(where(node), name, problem.what());
    }
    if (!setting.value) {
      rejected_.insert(name);
      return false;
    }
    if (const KeySpec* target = bound_target(spec, entry)) setting.unit = target->unit;
    if (spec.kind == Kind::path) {
      setting.content_digest = content_digest(std::get<std::string>(*setting.value));
    }
    settings_.push_back(std::move(setting));
    return true;
  }

  std::optional<Value> parse_value(const KeySpec& spec, const toml::node& node,
                                   const toml::table* entry, std::string& written) {
    switch (spec.kind) {
      case Kind::real:
        return parse_real(spec, node, entry, written);
      case Kind::integer:
        return parse_integer(spec, node);
      case Kind::flag:
        if (const auto flag = node.value_exact<bool>()) return Value(*flag);
        break;
      case Kind::text:
        if (const auto text = node.value_exact<std::string>()) return Value(*text);
        break;
      case Kind::choice:
        return parse_choice(spec, node);
      case Kind::real_list:
        return parse_list(spec, node);
      case Kind::choice_list:
        return parse_word_list(spec, node);
      case Kind::path:
        if (const auto text = node.value_exact<std::string>()) {
          return Value((file_.parent_path() / *text).lexically_normal().string());
        }
        break;
      case Kind::key_name:
        return parse_key_name(spec, node);
    }
    return wrong_type(spec, node);
  }

  [[noreturn]] static std::optional<Value> wrong_type(const KeySpec& spec, const toml::node& node) {
    throw BadValue(fmt::format("expected {}, got {}", expected_noun(spec), kind_noun(node.type())));
  }

  std::optional<double> number_in(const KeySpec& spec, std::string_view unit,
                                  const toml::node& node, std::string& written) {
    double number = 0.0;
    if (const auto integer = node.value_exact<std::int64_t>()) {
      number = static_cast<double>(*integer);
    } else if (const auto real = node.value_exact<double>()) {
      number = *real;
    } else if (const auto text = node.value_exact<std::string>()) {
      number = quantity_to_si(*text, unit);
      written = *text;
    } else {
      return std::nullopt;
    }
    if (!std::isfinite(number)) throw BadValue("is not a finite number");
    if (!spec.range.contains(number)) {
      // In the unit the value was written in: "-30 um is outside the allowed range (0 um, inf)".
      const std::string written_unit = written.empty() ? "" : split_quantity(written).unit;
      if (!written_unit.empty()) {
        throw BadValue(fmt::format("{} is outside the allowed range {}", written,
                                   spec.range.describe([&](double bound) {
                                     return quantity_text(bound, written_unit, unit, 10);
                                   })));
      }
      throw BadValue(fmt::format("{:.10g}{} is outside the allowed range {}", number,
                                 unit == "1" ? "" : fmt::format(" {}", unit),
                                 spec.range.describe()));
    }
    return number;
  }

  std::optional<Value> parse_real(const KeySpec& spec, const toml::node& node,
                                  const toml::table* entry, std::string& written) {
    if (spec.unit_from.empty()) {
      if (const auto number = number_in(spec, spec.unit, node, written)) return Value(*number);
      return wrong_type(spec, node);
    }
    // A bound of a design factor: unit and range are those of the key the factor names.
    const KeySpec* target = bound_target(spec, entry);
    if (target == nullptr) return std::nullopt;  // reported at `key`
    KeySpec bound = *target;
    if (const auto number = number_in(bound, target->unit, node, written)) return Value(*number);
    KeySpec described = spec;
    described.unit = target->unit;
    return wrong_type(described, node);
  }

  /// For a key whose unit is that of a key or quantity named in its entry (design bounds,
  /// constraint limits): that key or quantity, if it is numeric; otherwise nullptr.
  const KeySpec* bound_target(const KeySpec& spec, const toml::table* entry) const {
    if (spec.unit_from.empty() || entry == nullptr) return nullptr;
    const toml::node* named = entry->get(spec.unit_from);
    const auto key_name = named == nullptr ? std::nullopt : named->value_exact<std::string>();
    return key_name ? schema_.unit_source(*key_name) : nullptr;
  }

  std::optional<Value> parse_integer(const KeySpec& spec, const toml::node& node) {
    const auto integer = node.value_exact<std::int64_t>();
    if (!integer) return wrong_type(spec, node);
    if (!spec.range.contains(static_cast<double>(*integer))) {
      throw BadValue(
          fmt::format("{} is outside the allowed range {}", *integer, spec.range.describe()));
    }
    return Value(*integer);
  }

  std::optional<Value> parse_word_list(const KeySpec& spec, const toml::node& node) {
    const toml::array* items = node.as_array();
    if (items == nullptr) return wrong_type(spec, node);
    std::vector<std::string> words;
    for (const toml::node& item : *items) {
      const auto word = item.value_exact<std::string>();
      if (!word) return wrong_type(spec, item);
      check_choice(spec, *word);
      if (std::find(words.begin(), words.end(), *word) != words.end()) {
        throw BadValue(fmt::format("names '{}' twice", *word));
      }
      words.push_back(*word);
    }
    if (words.empty()) throw BadValue("must not be an empty list");
    return Value(std::move(words));
  }

  void check_choice(const KeySpec& spec, const std::string& word) const {
    if (std::find(spec.choices.begin(), spec.choices.end(), word) != spec.choices.end()) return;
    const std::string hint = schema_.nearest(word, spec.choices);
    throw BadValue(fmt::format("'{}' is not one of {}{}", word, fmt::join(spec.choices, ", "),
                               hint.empty() ? "" : fmt::format("; did you mean {}?", hint)));
  }

  std::optional<Value> parse_choice(const KeySpec& spec, const toml::node& node) {
    const auto word = node.value_exact<std::string>();
    if (!word) return wrong_type(spec, node);
    check_choice(spec, *word);
    return Value(*word);
  }

  std::optional<Value> parse_list(const KeySpec& spec, const toml::node& node) {
    const toml::array* items = node.as_array();
    if (items == nullptr) return wrong_type(spec, node);
    std::vector<double> numbers;
    for (const toml::node& item : *items) {
      std::string ignored;
      const auto number = number_in(spec, spec.unit, item, ignored);
      if (!number) return wrong_type(spec, item);
      numbers.push_back(*number);
    }
    if (numbers.empty()) throw BadValue("must not be an empty list");
    return Value(std::move(numbers));
  }

  std::optional<Value> parse_key_name(const KeySpec& spec, const toml::node& node) {
    const auto name = node.value_exact<std::string>();
    if (!name) return wrong_type(spec, node);
    const KeySpec* target = schema_.find_key(*name);
    const bool usable = target != nullptr && target->is_numeric() &&
                        !schema_.find_section(target->section())->is_table_array &&
                        !schema_.find_section(target->section())->campaign_only &&
                        !schema_.find_section(target->section())->calibration_only;
    if (usable) return Value(*name);
    std::vector<std::string> numeric;
    for (const KeySpec& key : schema_.keys()) {
      const Section* section = schema_.find_section(key.section());
      if (key.is_numeric() && !section->is_table_array && !section->campaign_only &&
          !section->calibration_only) {
        numeric.push_back(key.name);
      }
    }
    const std::string hint = schema_.nearest(*name, numeric);
    throw BadValue(fmt::format("'{}' is not a numeric input key{}", *name,
                               hint.empty() ? "" : fmt::format("; did you mean {}?", hint)));
  }

  // --- defaults -------------------------------------------------------------------------------

  const Setting* set_already(std::string_view name) const {
    const auto it = std::find_if(settings_.begin(), settings_.end(),
                                 [&](const Setting& s) { return s.name == name; });
    return it == settings_.end() ? nullptr : &*it;
  }

  void fill_missing() {
    const std::string preset_name = preset_in_use();
    const MaterialPreset* preset = find_material_preset(preset_name);
    for (const Section& section : schema_.sections()) {
      if (section.campaign_only && !is_campaign_) continue;
      if (section.calibration_only && !is_calibration_) continue;
      if (section.is_table_array) {
        fill_table_array(section);
        continue;
      }
      for (const KeySpec* spec : schema_.keys_of(section.name)) {
        if (is_given(spec->name)) continue;
        fill_key(*spec, spec->name, preset, preset_name);
      }
    }
  }

  /// Set by the file, or written there with a value that was rejected (and reported).
  bool is_given(const std::string& name) const {
    return set_already(name) != nullptr || rejected_.count(name) > 0;
  }

  std::string preset_in_use() const {
    const Setting* chosen = set_already("material.preset");
    if (chosen != nullptr) return std::get<std::string>(*chosen->value);
    return std::get<std::string>(*schema_.find_key("material.preset")->default_value);
  }

  void fill_key(const KeySpec& spec, const std::string& name, const MaterialPreset* preset,
                const std::string& preset_name) {
    Setting setting{name,      &spec, std::nullopt, Origin::unset, root_location_, "", "",
                    spec.unit, ""};
    switch (spec.fallback) {
      case Fallback::value:
        setting.value = spec.default_value;
        setting.origin = Origin::fallback;
        break;
      case Fallback::preset:
        if (preset == nullptr) return;  // the unknown preset is reported where it was written
        setting.value = preset->values.at(spec.leaf());
        setting.origin = Origin::preset;
        setting.origin_detail = preset_name;
        break;
      case Fallback::optional:
        if (auto table = preset_table(spec, preset)) {
          setting.value = std::move(*table);
          setting.origin = Origin::preset;
          setting.origin_detail = preset_name;
        }
        break;
      case Fallback::required:
        error(location_of_table(name), name, "required key is missing");
        return;
    }
    settings_.push_back(std::move(setting));
  }

  /// Written in the file (accepted or rejected), not filled in since.
  bool in_file(const std::string& name) const {
    const Setting* setting = set_already(name);
    return (setting != nullptr && setting->origin == Origin::file) || rejected_.count(name) > 0;
  }

  bool temperature_dependent() const {
    const Setting* flag = set_already("material.temperature_dependent");
    return flag != nullptr && flag->value && std::get<bool>(*flag->value);
  }

  /// With material.temperature_dependent on, the preset's table for a table key when the file
  /// sets neither key of its pair (a pair the file sets is the file's, checked as a pair). A
  /// preset without the table leaves the key unset: the consistency check refuses that.
  std::optional<std::vector<double>> preset_table(const KeySpec& spec,
                                                  const MaterialPreset* preset) const {
    if (preset == nullptr || !temperature_dependent()) return std::nullopt;
    for (const std::string& property : tabulated_properties()) {
      const std::string temperatures = fmt::format("material.{}_table_temperatures", property);
      const std::string values = fmt::format("material.{}_table_values", property);
      if (spec.name != temperatures && spec.name != values) continue;
      if (in_file(temperatures) || in_file(values)) return std::nullopt;
      const auto table = preset->tables.find(property);
      if (table == preset->tables.end()) return std::nullopt;
      return spec.name == temperatures ? table->second.temperatures : table->second.values;
    }
    return std::nullopt;
  }

  Location location_of_table(const std::string& name) const {
    const auto table = table_locations_.find(name.substr(0, name.rfind('.')));
    return table == table_locations_.end() ? root_location_ : table->second;
  }

  void fill_table_array(const Section& section) {
    std::size_t count = table_array_sizes_[section.name];
    if (count == 0 && section.name == "stage") count = add_reference_cycle();
    if (count == 0 && section.name == "design.factor") {
      error(root_location_, "design.factor",
            "a campaign needs at least one [[design.factor]] (key, min, max)");
    }
    for (std::size_t index = 1; index <= count; ++index) {
      const std::string entry = fmt::format("{}[{}]", section.name, index);
      if (!entry_variants_.count(entry)) continue;  // its discriminator was wrong: reported
      for (const KeySpec* spec : schema_.keys_of(section.name)) {
        const std::string name = entry_key(section.name, index, spec->leaf());
        if (applies(*spec, entry_variants_[entry]) && !is_given(name)) {
          fill_key(*spec, name, nullptr, "");
        }
      }
    }
  }

  std::size_t add_reference_cycle() {
    const KeySpec* type = schema_.find_key("stage.type");
    std::size_t index = 0;
    for (const char* stage : {"deposit", "recoat", "laser", "hold"}) {
      ++index;
      settings_.push_back({entry_key("stage", index, "type"), type, Value(std::string(stage)),
                           Origin::fallback, root_location_, "", "", "", ""});
      entry_variants_[fmt::format("stage[{}]", index)] = stage;
    }
    return index;
  }

  /// Sections in schema order, entries of an array by index, keys in declaration order.
  void sort_in_schema_order() {
    const auto rank = [&](const Setting& setting) {
      const Section* section = schema_.find_section(setting.spec->section());
      const auto section_rank = section - schema_.sections().data();
      const auto key_rank = setting.spec - schema_.keys().data();
      std::size_t entry = 0;
      if (const auto open = setting.name.find('['); open != std::string::npos) {
        entry = std::stoul(setting.name.substr(open + 1));
      }
      return std::tuple(section_rank, entry, key_rank);
    };
    std::stable_sort(settings_.begin(), settings_.end(),
                     [&](const Setting& a, const Setting& b) { return rank(a) < rank(b); });
  }

  const Schema& schema_;
  std::filesystem::path file_;
  Location root_location_;
  std::vector<Setting> settings_;
  std::vector<Diagnostic> diagnostics_;
  std::set<std::string> seen_;
  std::set<std::string> rejected_;
  std::map<std::string, Location> written_;  ///< each section and key the file sets, and where
  std::map<std::string, Location> table_locations_;
  std::map<std::string, std::size_t> table_array_sizes_;
  std::map<std::string, std::string> entry_variants_;
  bool is_campaign_ = false;
  bool is_calibration_ = false;
};

}  // namespace

Config parse_input(std::string_view text, const std::filesystem::path& file_name,
                   const Schema& schema) {
  toml::table root;
  try {
    root = toml::parse(text, file_name.string());
  } catch (const toml::parse_error& problem) {
    const auto& begin = problem.source().begin;
    throw InputError({file_name.string(), begin.line, begin.column}, "",
                     fmt::format("TOML syntax: {}", problem.description()));
  }
  return Resolver(schema, file_name).resolve(root);
}

Config load_input(const std::filesystem::path& file, const Schema& schema) {
  return load_input_text(read_bounded(file, kMaximumInputBytes, {file.string(), 0, 0}), file,
                         schema);
}

Config load_input_text(const std::string& text, const std::filesystem::path& file,
                       const Schema& schema) {
  check_toml_text(text, file);
  // An empty or comment-only file is most likely a mistake (the wrong file, one not yet
  // written); run as the whole default reference case it would run for minutes.
  bool sets_something = false;
  try {
    sets_something = !toml::parse(text, file.string()).empty();
  } catch (const toml::parse_error&) {
    sets_something = true;  // parse_input reports the syntax error where it is
  }
  if (!sets_something) {
    throw InputError({file.string(), 0, 0}, "",
                     "this file sets nothing (an empty file is not the default reference case: "
                     "write the sections to run, e.g. [laser] power = \"300 W\")");
  }
  return parse_input(text, file, schema);
}

}  // namespace dmls::config
