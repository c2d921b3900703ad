#pragma once
// What a calibration file asks (`dmls-study calibrate FILE`): the parameters to fit, the
// observations to fit them to, and the size of the design and of the posterior, read once.
//
// The loader has checked every key (docs/calibration.md); this is the typed form the plan, the
// fit and the outputs work from, in SI units.

#include <optional>
#include <string>
#include <vector>

#include "config/assignments.hpp"
#include "config/config.hpp"
#include "optimizer/prior.hpp"

namespace dmls::calibration {

/// A model parameter nobody measured, with its bounds and prior (SI).
struct Parameter {
  std::string key{};  ///< "laser.absorptivity"
  std::string unit{};
  optimizer::Prior prior{};  ///< its lower and upper are the parameter's bounds
};

/// A process setting: numeric keys and their values, sorted by key so equal settings compare
/// equal however they were written.
struct ProcessSetting {
  std::vector<config::Assignment> values{};
  bool operator==(const ProcessSetting& other) const;
  /// "laser.power = 300 W, laser.speed = 800 mm/s", as written.
  std::string text() const;
};

/// One measurement: a response at a setting (value ± uncertainty), or the ratio of the response
/// at `at` to the response at `reference`.
struct Observation {
  std::size_t row = 0;  ///< 1-based, as [[calibration.observation]] entries are numbered
  std::string response{};
  std::string unit{};  ///< the response's SI unit ("1" for a ratio's value)
  ProcessSetting at{};
  std::optional<ProcessSetting> reference{};
  double value = 0.0;
  double uncertainty = 0.0;
  bool held_out = false;
  std::string source{};

  std::string origin{};  ///< "calibration.observation[2]", or "rows.csv:3" for a file's row

  bool is_ratio() const { return reference.has_value(); }
  /// Where the row was written, for messages.
  const std::string& key() const { return origin; }
};

struct CalibrationSettings {
  std::string name{};
  int samples = 12;
  int replicates = 1;
  unsigned long seed = 1;
  int chains = 4;
  int posterior_samples = 5000;
  bool verify = true;
  std::vector<Parameter> parameters{};
  std::vector<Observation> observations{};
};

/// The calibration settings of a loaded calibration file; `file_stem` names it when
/// calibration.name is unset. Reads calibration.observations_file too, and throws
/// config::InputError at that key naming the file's line when a row of it is wrong.
CalibrationSettings read_calibration_settings(const config::Config& config,
                                              const std::string& file_stem);

}  // namespace dmls::calibration
