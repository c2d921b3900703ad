#pragma once
// The input schema: every key the program reads, declared once.
//
// A KeySpec states a key's dotted name, kind, SI unit, default, allowed range and a one-line
// description. The same declarations validate and complete an input file (loader), print the
// resolved input (`dmls-study check`) and generate docs/input-reference.md, so the documentation
// cannot drift from what the program accepts. Sections group keys; a section may be an array of
// tables ([[stage]], [[design.factor]]) whose entries are told apart by a discriminator key.

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "value.hpp"

namespace dmls::config {

enum class Kind {
  real,         ///< a quantity: number in SI or a string with a unit
  integer,      ///< a whole number
  flag,         ///< true or false
  text,         ///< free text
  choice,       ///< one of a fixed set of words
  real_list,    ///< a list of quantities
  choice_list,  ///< a list of distinct words, each from a fixed set
  path,         ///< a file path, relative to the input file's folder
  key_name,     ///< the dotted name of another numeric key (design factors)
};

/// How a key obtains its value when the file does not give one.
enum class Fallback {
  value,     ///< the declared default
  preset,    ///< the value of the selected material preset
  optional,  ///< stays unset; the description says what happens then
  required,  ///< the file must give it
};

/// An interval of allowed numeric values; open or closed at either end.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double number) const;
  bool is_unbounded() const;
  /// "(0, 1]", "[0, inf)"; in SI units, or each finite bound as `bound` writes it ("(0 um, inf)").
  std::string describe(const std::function<std::string(double)>& bound = {}) const;
};

struct KeySpec {
  std::string name;  ///< dotted; keys of an array of tables are "stage.duration"
  Kind kind = Kind::real;
  std::string unit;  ///< SI unit of real and real_list keys, "1" for pure numbers
  Fallback fallback = Fallback::value;
  std::optional<Value> default_value;
  Range range;
  std::vector<std::string> choices;  ///< the allowed words of a choice key
  std::string description;
  /// For keys of an array of tables: the discriminator values whose entries accept the key (empty:
  /// every entry).
  std::vector<std::string> only_for;
  /// For real keys whose unit is that of another key (design bounds): the sibling key naming it.
  std::string unit_from;

  std::string section() const;  ///< "laser" for "laser.power"
  std::string leaf() const;     ///< "power" for "laser.power"
  bool is_numeric() const { return kind == Kind::real || kind == Kind::integer; }
};

/// A named quantity that is not an input key but whose unit keys may borrow through `unit_from`
/// (a campaign's responses: constraint bounds are written in the response's unit).
struct NamedQuantity {
  std::string name;
  std::string unit;  ///< SI
};

struct Section {
  std::string name;  ///< "laser", "stage", "design.factor"
  std::string description;
  bool is_table_array = false;
  std::string discriminator;   ///< key of an entry that selects its kind ("type"), if any
  bool campaign_only = false;  ///< belongs to a campaign file, ignored by `simulate`
  /// Belongs to a calibration file (`dmls-study calibrate`), ignored by `simulate`.
  bool calibration_only = false;
};

class Schema {
 public:
  Schema(std::vector<Section> sections, std::vector<KeySpec> keys,
         std::vector<NamedQuantity> quantities = {});

  const std::vector<Section>& sections() const { return sections_; }
  const std::vector<KeySpec>& keys() const { return keys_; }

  const Section* find_section(std::string_view name) const;
  const KeySpec* find_key(std::string_view dotted_name) const;
  std::vector<const KeySpec*> keys_of(std::string_view section) const;
  /// The key a `unit_from` key takes its unit and range from: a numeric key of that name, or a
  /// named quantity (unbounded); nullptr for neither.
  const KeySpec* unit_source(std::string_view name) const;

  /// The closest known name to a misspelt one (within an edit distance that makes sense for its
  /// length), or empty. `candidates` restricts the search; empty means every key and section.
  std::string nearest(std::string_view name, const std::vector<std::string>& candidates = {}) const;

 private:
  std::vector<Section> sections_;
  std::vector<KeySpec> keys_;
  std::vector<KeySpec> quantities_;  ///< the named quantities as unbounded real keys
};

/// The names the schema offers whose lists belong to the layers above config/, which implement
/// their entries: the campaign's responses (with their units: thresholds and constraints are
/// written in them), the design methods and the surrogate models. The study gives them
/// (campaign::study_schema) so that each list is kept once, where its entries are made.
struct Vocabulary {
  std::vector<NamedQuantity> responses;
  std::vector<std::string> design_methods;    ///< design.method
  std::vector<std::string> surrogate_models;  ///< surrogate.model
  /// The keys of the options the design methods and the surrogate models declare
  /// (design.<option>, surrogate.<option>), built from their declarations by the study.
  std::vector<KeySpec> design_options;
  std::vector<KeySpec> surrogate_options;
};

/// The schema of dmls-study's simulation, campaign and calibration files, offering `vocabulary`'s
/// names.
Schema input_schema(const Vocabulary& vocabulary);

/// The most points a design may hold (design.samples' range; a factorial's levels^factors): a
/// bound that keeps a mistyped count from filling the memory, far above any campaign of
/// simulations that take seconds each.
inline constexpr double kMaximumDesignPoints = 1e5;

/// The most layers a run may have (bed.layers' range): each is a DEM pour, so far above any run;
/// a bound that keeps the count within the int the engine counts layers in (4294967297 used to
/// run one layer) and a design factor's values within what a whole number holds.
inline constexpr double kMaximumLayers = 1e6;

/// The candidate closest to a misspelt `name`, within a third of the length of its last dotted
/// part (at least one edit); a candidate that differs from it only in case ("in718" for IN718)
/// first, however long; empty when none is that close.
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

/// Edit distance (insertions, deletions, substitutions, adjacent transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace dmls::config
