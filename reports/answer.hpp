#pragma once
// The campaign's answer in words and in the factors' input units: what to set, what that is
// predicted to give, what the verification run gave, which limits decide it, and what limits
// the trust in it (noise, fit quality, a bound, a better point already run).
//
// One function composes it from optimum.json alone, so that the end of a campaign's run, the top
// of report.html and optimum.json's own `answer` say the same thing in the same words.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace dmls::reports {

/// A recommended factor setting in the factor's display unit.
struct AnswerSetting {
  std::string factor{};
  double value = 0.0;
  std::string unit{};                   ///< display unit ("" when dimensionless)
  std::optional<double> low{}, high{};  ///< the optimum's interval, in `unit`
  std::string position{};               ///< interior, lower, upper (bound of the design), fixed
};

/// One fact of the answer: "recommended settings", "predicted <objective>", "verification", ...
struct AnswerStatement {
  std::string label{};
  std::string text{};
};

struct Answer {
  std::vector<AnswerSetting> settings{};
  std::vector<AnswerStatement> statements{};  ///< the recommended settings first
  std::vector<std::string> warnings{};        ///< what limits the trust in the answer

  /// "label: text" per statement, then "warning: ..." per warning (or "warnings: none").
  std::vector<std::string> lines() const;
  /// optimum.json's `answer`: settings (value, unit, interval, position), statements, warnings.
  nlohmann::json to_json() const;
};

/// Below this leave-one-out Q² of the objective's surrogate the answer warns that the model
/// predicts poorly: half the variance of left-out points unexplained.
inline constexpr double kPoorFitQ2 = 0.5;
/// A verification this many sd from the prediction says the surrogate misjudged the optimum.
inline constexpr double kVerificationMisfit = 2.0;

/// optimum.json's relation token in words: "at_least" is "at least", "at_most" "at most".
std::string relation_words(const std::string& relation);

/// The answer from the content of optimum.json (docs/campaigns.md). Keys that older stores lack
/// (units of constraints, the objective's model) leave their statement out. Throws
/// nlohmann::json::exception when a key it needs is missing or of the wrong type.
Answer compose_answer(const nlohmann::json& optimum);

/// The answer of the campaign store in `directory`, when it has an optimum.json. Throws
/// ReportError naming the file when it is malformed.
std::optional<Answer> read_answer(const std::filesystem::path& directory);

}  // namespace dmls::reports
