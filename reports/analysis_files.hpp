#pragma once
// The campaign analysis's records as the report shows them: surrogate.json (docs/campaigns.md,
// each model record as docs/surrogates.md describes) and optimum.json (docs/campaigns.md), read
// into plain records. Values stay in SI, as stored.

#include <fmt/format.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reports/campaign_files.hpp"
#include "reports/report_error.hpp"

namespace dmls::reports {

/// The folder of a campaign store that holds the analysis tables: the surrogates' predictions
/// (loo_, surrogate_grid_, slice_<response>...csv), sensitivity.csv, main_effects.csv and the
/// trade-off's pareto.csv. The campaign writes them there and the report reads them from there,
/// so the store's root keeps the few files a user opens first (docs/output.md).
inline constexpr const char* kAnalysisFolder = "analysis";

/// `name` in the analysis folder of the store at `store` (relative when `store` is empty).
inline std::filesystem::path analysis_file(const std::filesystem::path& store,
                                           const std::string& name) {
  return store / kAnalysisFolder / name;
}

/// One model `surrogate.model = "auto"` tried: its leave-one-out RMSE, or why it failed.
struct CandidateModel {
  std::string model{};
  std::optional<double> loo_rmse{};
  std::string failure{};
};

struct FittedResponse {
  std::string name{};
  std::string unit{};   ///< SI
  std::string model{};  ///< the model's label, e.g. "kriging (matern52, constant trend)"
  std::size_t points = 0;
  std::optional<double> loo_rmse{};
  std::optional<double> loo_q2{};
  /// The fitted model in a line: kriging's kernel, length-scales and nugget, or a polynomial's R².
  std::string details{};
  std::vector<CandidateModel> candidates{};
  /// The noise of one run, the sd of the factors' effect, and whether that effect stands out of
  /// the noise (with replicates: the ANOVA's p-value); absent in stores written before them.
  std::optional<double> noise_sd{};
  std::optional<double> signal_sd{};
  std::optional<double> anova_p{};
  std::optional<bool> distinguishable{};
  /// The values the response can take (a fraction: [0, 1]); absent in stores written before it.
  std::optional<double> minimum{};
  std::optional<double> maximum{};
};

struct SkippedResponse {
  std::string name{};
  std::string reason{};
};

struct SurrogateRecords {
  std::vector<FittedResponse> responses{};
  std::vector<SkippedResponse> skipped{};
};

struct OptimumVariable {
  std::string name{};
  double value = 0.0;   ///< SI
  std::string bound{};  ///< lower, upper or interior
};

struct OptimumConstraint {
  std::string name{};
  std::string response{};  ///< the limited response (the name in stores written before it)
  std::string unit{};      ///< its SI unit ("" in stores written before it)
  double value = 0.0;      ///< SI, predicted
  std::string relation{};
  double limit = 0.0;
  bool satisfied = false;
  bool active = false;
};

struct PredictionAtOptimum {
  std::string response{};
  std::string unit{};  ///< SI
  double mean = 0.0;
  double sd = 0.0;  ///< of a new simulation
};

/// A prediction at the verification point beside the simulated value.
struct VerifiedResponse {
  std::string response{};
  double predicted = 0.0;
  double sd = 0.0;
  std::optional<double> simulated{};
  std::optional<double> standardised{};  ///< (simulated - predicted) / sd
};

struct VerifiedConstraint {
  std::string response{};
  std::optional<double> simulated{};
  std::optional<double> min{};
  std::optional<double> max{};
  bool satisfied = false;
};

struct Verification {
  int id = 0;
  std::string status{};  ///< done, failed or pending
  std::string error{};
  std::vector<VerifiedResponse> responses{};
  std::vector<VerifiedConstraint> constraints{};
};

/// optimum.json's `trade_off` (optimize.trade_off): the second goal and its value at the optimum;
/// the front itself is pareto.csv.
struct TradeOffRecord {
  std::string response{};
  std::string unit{};   ///< SI
  std::string sense{};  ///< minimize or maximize
  double at_optimum = 0.0;
};

struct OptimumRecord {
  std::string objective{};
  std::string sense{};  ///< minimize or maximize
  double objective_value = 0.0;
  bool feasible = false;
  std::vector<std::pair<std::string, double>> point{};  ///< every factor, SI
  std::vector<OptimumVariable> variables{};
  std::vector<OptimumConstraint> constraints{};
  std::vector<PredictionAtOptimum> predicted{};
  std::optional<Verification> verification{};
  std::optional<TradeOffRecord> trade_off{};
};

/// The record `read` makes of a JSON file of the store, when the file exists; a malformed one (a
/// missing key, a wrong type, another format) is reported as a ReportError naming the file.
template <typename Record, typename Read>
std::optional<Record> read_record(const std::filesystem::path& file, Read read) {
  const std::optional<nlohmann::json> text = optional_json(file);
  if (!text) return std::nullopt;
  try {
    return read(*text);
  } catch (const std::exception& malformed) {
    throw ReportError(fmt::format("{}: not as docs/campaigns.md describes it: {}", file.string(),
                                  malformed.what()));
  }
}

/// surrogate.json in `directory`, when it exists. Throws ReportError naming the file and the
/// key when it is malformed or of another format.
std::optional<SurrogateRecords> read_surrogate_records(const std::filesystem::path& directory);

/// optimum.json in `directory`, when it exists. Throws ReportError naming the file and the key
/// when it is malformed.
std::optional<OptimumRecord> read_optimum_record(const std::filesystem::path& directory);

}  // namespace dmls::reports
