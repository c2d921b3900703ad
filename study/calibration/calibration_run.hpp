#pragma once
// `dmls-study calibrate FILE`: the design's simulations, the fit, the posterior, the
// verification at the fitted parameters, and what the store keeps of them.
//
// The calibration's store (out/<name>/) holds two campaign stores — design/ (the Latin
// hypercube over the parameters at every setting, with the surrogates of the observed
// responses) and verification/ (every setting at the fitted parameters) — and calibration.json
// and posterior.csv (docs/calibration.md). Both campaigns resume as campaigns do, so a
// calibration killed at any point loses no finished simulation, and the fit, being
// deterministic for its seed, comes out the same.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/calibration_settings.hpp"
#include "config/config.hpp"

namespace dmls::calibration {

struct CalibrationOptions {
  std::filesystem::path directory{};
  int threads = 1;
  bool restart = false;
  bool dry_run = false;
  bool terminal = false;
  /// Called once the calibration is accepted, before anything is written (the CLI starts the
  /// log there).
  std::function<void()> accepted{};
  /// Called with each campaign's store once its simulations are done (the CLI writes its report).
  std::function<void(const std::filesystem::path&)> campaign_done{};
};

struct CalibrationOutcome {
  int simulations = 0;
  int failed = 0;
  nlohmann::json record{};            ///< calibration.json
  std::vector<std::string> answer{};  ///< the paragraph for the screen, a line each
  /// The rows fitted (not held out) that the verification at the fitted parameters does not
  /// reproduce within two of their uncertainties: the calibrated model is held to the rows it
  /// was fitted to, and `calibrate` fails when it misses one. A held-out row that differs is a
  /// finding about the model's predictions, not a failure.
  std::vector<int> missed_fitted_rows{};
};

/// Runs (or, with dry_run, describes) the calibration of the loaded calibration file `config`,
/// whose text is `input_text`. Throws config::InputError, campaign::StoreMismatch and
/// campaign::Interrupted as campaigns do.
CalibrationOutcome run_calibration(const config::Config& config, const std::string& input_text,
                                   const CalibrationSettings& settings,
                                   const CalibrationOptions& options);

}  // namespace dmls::calibration
