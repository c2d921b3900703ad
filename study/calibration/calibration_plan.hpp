#pragma once
// The simulations a calibration runs: a Latin hypercube over the parameters at every distinct
// process setting of the observations, as one campaign (design/ in the calibration's store).
//
// Running them as a campaign gives the calibration what campaigns have: beds poured once and
// reused, replicates, a store that resumes after kill -9, MPI-free threads, the surrogates. The
// campaign's factors are the parameters and the setting keys whose values differ between
// settings; a key every setting gives the same value is written into the input instead.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "calibration/calibration_settings.hpp"
#include "config/config.hpp"

namespace dmls::calibration {

struct CalibrationPlan {
  /// The distinct settings of the observations (their `at`, then their reference), each with
  /// every setting key: a key a setting does not name takes the input's value.
  std::vector<ProcessSetting> settings{};
  std::vector<std::string> varying{};              ///< setting keys that differ between settings
  std::vector<config::Assignment> constant{};      ///< setting keys with one value everywhere
  Eigen::MatrixXd parameter_design{};              ///< samples × parameters, SI
  std::vector<std::string> factors{};              ///< parameter keys, then the varying keys
  std::vector<double> factor_min{}, factor_max{};  ///< the campaign's factor bounds, SI

  /// The index in `settings` of a setting (every key resolved as in `settings`).
  std::size_t index_of(const ProcessSetting& setting) const;
  /// The campaign's factor vector for parameters `theta` at setting `s`.
  Eigen::VectorXd point(const Eigen::VectorXd& theta, std::size_t s) const;
  /// Every design point: the parameter design at each setting in turn, one row per point.
  Eigen::MatrixXd design_points() const;
};

/// The plan of a loaded calibration file.
CalibrationPlan make_calibration_plan(const config::Config& config,
                                      const CalibrationSettings& settings);

/// The TOML text of a campaign over the plan's `points` (rows in the order of `factors`), written
/// to `points_file`: the calibration file's input without its [calibration] sections, the
/// constant setting keys set, `[campaign]` (name, seed, replicates), a list design over the
/// factors, and, when `fit` is set, `[surrogate]` kriging of the observed responses.
std::string campaign_text(const std::string& input_text, const CalibrationSettings& settings,
                          const CalibrationPlan& plan, const std::string& name,
                          const std::filesystem::path& points_file, bool fit);

/// Writes `points` (columns: the plan's factors, SI, 17 digits) to `file`, as a list design reads.
void write_points(const CalibrationPlan& plan, const Eigen::MatrixXd& points,
                  const std::filesystem::path& file);

}  // namespace dmls::calibration
