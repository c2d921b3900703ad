#pragma once
// The resolved input: every key of the schema with its value and where the value came from.
//
// A Config is what the loader makes of an input file once it is valid: each key the file set,
// each default, each preset value, each optional key left unset. Keys of arrays of tables are
// named with a 1-based index, "stage[2].duration". The later layers read typed values from it by
// dotted name; a campaign overrides factor values with set(), which checks the key's range.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostic.hpp"
#include "schema.hpp"
#include "value.hpp"

namespace dmls::config {

enum class Origin {
  file,      ///< written in the input file
  fallback,  ///< the schema's default
  preset,    ///< taken from the material preset
  unset,     ///< optional key, not given
  design,    ///< set by a campaign's design point
};

struct Setting {
  std::string name;  ///< "laser.power", "stage[2].duration"
  const KeySpec* spec = nullptr;
  std::optional<Value> value;
  Origin origin = Origin::unset;
  Location where;             ///< where the file set it (origin file)
  std::string written;        ///< the value as written when it carried a unit ("800 mm/s")
  std::string origin_detail;  ///< the preset's name (origin preset)
  std::string unit;           ///< SI unit of the value; that of the named key for design bounds
  /// For a path key: content_digest() of the file when the input was loaded.
  std::string content_digest;
};

/// The name of key `leaf` in entry `index` (1-based) of array of tables `array`.
std::string entry_key(std::string_view array, std::size_t index, std::string_view leaf);

class Config {
 public:
  /// `settings` are those of keys of `schema`, which must outlive the Config.
  Config(std::string source_file, std::vector<Setting> settings, const Schema& schema);

  const std::string& source_file() const { return source_file_; }
  /// The schema the input was read with (for the rules that need its other keys and sections).
  const Schema& schema() const { return *schema_; }
  const std::vector<Setting>& settings() const { return settings_; }
  const Setting* find(std::string_view name) const;
  bool has_value(std::string_view name) const;

  double real(std::string_view name) const;
  std::optional<double> optional_real(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  bool flag(std::string_view name) const;
  const std::string& text(std::string_view name) const;
  std::optional<std::string> optional_text(std::string_view name) const;
  const std::vector<double>& real_list(std::string_view name) const;
  const std::vector<std::string>& word_list(std::string_view name) const;

  /// The SI `value` of a quantity of key `name`'s kind, for a message: in the unit the file wrote
  /// that key in ("100 um"), else as quantity_text shows SI ("30 um", "1300 K"); `digits`
  /// significant digits.
  std::string shown(std::string_view name, double value, int digits = 6) const;

  /// Number of entries of an array of tables ("stage", "design.factor").
  std::size_t entries(std::string_view array) const;
  /// True when the file has campaign sections.
  bool is_campaign() const;
  /// True when the file has calibration sections (`dmls-study calibrate`).
  bool is_calibration() const;

  /// Overrides a numeric key (a design point's factor value). Throws InputError when the key is
  /// not numeric or the value is outside the key's range.
  void set(std::string_view name, double value, Origin origin = Origin::design);

 private:
  const Setting& at(std::string_view name) const;
  template <typename T>
  const T& get(std::string_view name) const;

  std::string source_file_;
  std::vector<Setting> settings_;
  const Schema* schema_;  // a pointer, so that a Config stays copyable
};

/// A problem at `key`, located where the file set it (else at the whole file).
Diagnostic diagnostic_at(const Config& config, const std::string& key, const std::string& message);

/// Throws InputError at `key`, located where the file set it (else at the whole file).
[[noreturn]] void reject_at(const Config& config, const std::string& key,
                            const std::string& message);

}  // namespace dmls::config
