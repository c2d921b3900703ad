#include "campaign_comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "reports/answer.hpp"
#include "reports/display_units.hpp"
#include "reports/input_differences.hpp"
#include "reports/report_error.hpp"
#include "reports/shared_points.hpp"

namespace dmls::reports {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// Settings and predictions: three significant digits, as the answer gives them.
constexpr int kDigits = 3;
/// Means at the shared points: one digit more, so that a difference within the noise still shows.
constexpr int kMeanDigits = 4;
/// A spread is known to two digits at best from a few replicates.
constexpr int kSpreadDigits = 2;
constexpr const char* kMissing = "–";

std::string yes_if(bool differs) {
  return differs ? "yes" : "";
}

bool same_number(double a, double b) {
  return a == b || std::abs(a - b) <= kSameSettingTolerance * std::max(std::abs(a), std::abs(b));
}

/// "100 to 300 W", with " (log scale)" when the design spaces it logarithmically.
std::string factor_range(const CampaignFactor& f) {
  const DisplayUnit unit = display_unit(f.unit);
  return fmt::format("{} to {}{}", rounded(f.min * unit.scale, kMeanDigits),
                     quantity(f.max, f.unit, kMeanDigits), f.log_scale ? " (log scale)" : "");
}

const CampaignFactor* find_factor(const CampaignFiles& files, const std::string& key) {
  const auto it = std::find_if(files.factors.begin(), files.factors.end(),
                               [&key](const CampaignFactor& f) { return f.key == key; });
  return it == files.factors.end() ? nullptr : &*it;
}

/// The factors of both stores: the first's in its order, then those only the second varies.
std::vector<std::string> factor_keys(const CampaignFiles& first, const CampaignFiles& second) {
  std::vector<std::string> keys;
  for (const CampaignFactor& f : first.factors) keys.push_back(f.key);
  for (const CampaignFactor& f : second.factors) {
    if (!find_factor(first, f.key)) keys.push_back(f.key);
  }
  return keys;
}

/// The points a store ran, by kind, as results.csv counts them: "16 design, 4 refinement, 1
/// verification", and how many runs failed.
std::string points_run(const CampaignFiles& files) {
  std::map<std::string, std::set<std::string>> ids;
  std::vector<std::string> kinds;
  std::size_t failed = 0;
  for (std::size_t r = 0; r < files.results.rows(); ++r) {
    const std::string& kind = files.kind(r);
    if (ids[kind].empty()) kinds.push_back(kind);
    ids[kind].insert(files.results.text(r, "id"));
    failed += files.results.text(r, "status") == "failed" ? 1 : 0;
  }
  std::string text;
  for (const std::string& kind : kinds) {
    text += fmt::format("{}{} {}", text.empty() ? "" : ", ", ids[kind].size(), kind);
  }
  if (failed > 0) text += fmt::format(" ({} run{} failed)", failed, failed == 1 ? "" : "s");
  return text.empty() ? "none" : text;
}

/// The value a store's campaign file gives `key` as written, if it sets it.
std::optional<std::string> written(const std::vector<InputKey>& keys, const std::string& key) {
  const auto it =
      std::find_if(keys.begin(), keys.end(), [&key](const InputKey& k) { return k.name == key; });
  return it == keys.end() ? std::nullopt : std::optional(it->value);
}

/// The optimisation's constraints as written: "build_rate at least 80 mm^2/s".
std::string constraints_text(const std::vector<InputKey>& keys) {
  const std::string prefix = "optimize.constraint[";
  std::vector<std::string> entries;  // as input_keys names them, in the file's order
  for (const InputKey& k : keys) {
    if (k.name.rfind(prefix, 0) != 0) continue;
    const std::string entry = k.name.substr(0, k.name.find("].", prefix.size()) + 1);
    if (std::find(entries.begin(), entries.end(), entry) == entries.end()) entries.push_back(entry);
  }
  std::string text;
  for (const std::string& entry : entries) {
    std::string limits;
    if (auto min = written(keys, entry + ".min")) limits += "at least " + *min;
    if (auto max = written(keys, entry + ".max")) {
      limits += (limits.empty() ? "at most " : ", at most ") + *max;
    }
    text += fmt::format("{}{} {}", text.empty() ? "" : "; ",
                        written(keys, entry + ".response").value_or("?"), limits);
  }
  return text.empty() ? "none" : text;
}

std::string objective_text(const CampaignIntent& intent) {
  if (!intent.objective) return "none (no [optimize] objective)";
  return fmt::format("{} {}", intent.maximize ? "maximize" : "minimize", *intent.objective);
}

ComparisonSection design_section(const CampaignFiles& first, const CampaignFiles& second) {
  const std::vector<InputKey> a =
      input_keys(first.campaign_file, (first.directory / "campaign.toml").string());
  const std::vector<InputKey> b =
      input_keys(second.campaign_file, (second.directory / "campaign.toml").string());
  ComparisonTable table{"", {"", "A", "B", "differs"}, {}, {4, ColumnAlignment::left}};
  const auto row = [&table](const std::string& label, const std::string& x, const std::string& y,
                            std::optional<bool> differs = std::nullopt) {
    table.rows.push_back({label, x, y, yes_if(differs.value_or(x != y))});
  };
  for (const std::string& key : factor_keys(first, second)) {
    const CampaignFactor* fa = find_factor(first, key);
    const CampaignFactor* fb = find_factor(second, key);
    const bool differs = !fa || !fb || !same_number(fa->min, fb->min) ||
                         !same_number(fa->max, fb->max) || fa->log_scale != fb->log_scale ||
                         fa->unit != fb->unit;
    row(key, fa ? factor_range(*fa) : "not varied", fb ? factor_range(*fb) : "not varied", differs);
  }
  const auto design = [](const CampaignFiles& files) {
    return fmt::format("{}, {} points", files.manifest.value("method", std::string("?")),
                       files.design_points);
  };
  row("design", design(first), design(second));
  row("points run", points_run(first), points_run(second));
  const auto replicates = [](const std::vector<InputKey>& keys) {
    return written(keys, "campaign.replicates").value_or("1");
  };
  row("replicates", replicates(a), replicates(b));
  const auto seed = [](const std::vector<InputKey>& keys) {
    return written(keys, "campaign.seed").value_or("(not set)");
  };
  row("seed", seed(a), seed(b));
  row("objective", objective_text(first.intent), objective_text(second.intent));
  row("constraints", constraints_text(a), constraints_text(b));
  return {"Design", {table}};
}

// ---- the optimum ------------------------------------------------------------------------------

/// A setting as the answer gives it, with where it lies when that is on a bound of the design.
std::string setting_text(const AnswerSetting& s) {
  std::string text = rounded(s.value, kDigits) + (s.unit.empty() ? "" : " " + s.unit);
  if (s.position == "lower" || s.position == "upper") text += " (" + s.position + " bound)";
  if (s.position == "fixed") text += " (fixed)";
  return text;
}

std::string interval_text(const AnswerSetting& s) {
  if (!s.low) return kMissing;
  return rounded(*s.low, kDigits) + " to " + rounded(*s.high, kDigits) +
         (s.unit.empty() ? "" : " " + s.unit);
}

/// A difference with its unit and sign: "+3.2 W", "-0.00012".
std::string difference_text(double difference, const std::string& unit, int digits = kDigits) {
  if (!std::isfinite(difference)) return kMissing;
  const std::string number = rounded(difference, digits);
  return (difference > 0 ? "+" : "") + number + (unit.empty() ? "" : " " + unit);
}

const AnswerSetting* find_setting(const Answer& answer, const std::string& factor) {
  const auto it = std::find_if(answer.settings.begin(), answer.settings.end(),
                               [&factor](const AnswerSetting& s) { return s.factor == factor; });
  return it == answer.settings.end() ? nullptr : &*it;
}

/// A number of optimum.json about the objective, in its display unit.
struct ObjectiveValue {
  std::string name;
  std::string si_unit;
  double value = NAN;
  std::string spread;  ///< how sure: the interval of the prediction, the verification's ± 95 %
};

/// The objective's prediction at the optimum and, when it ran, the verification's mean.
std::pair<std::optional<ObjectiveValue>, std::optional<ObjectiveValue>> objective_values(
    const json& optimum) {
  const std::string name = optimum.at("objective_response").at("name");
  const std::string unit = optimum.at("objective_response").value("unit", std::string());
  const DisplayUnit shown = display_unit(unit);
  const json& predicted = optimum.at("predicted").at(name);
  const double mean = predicted.at("mean"), sd = predicted.at("sd");
  constexpr double kZ95 = 1.959964;
  ObjectiveValue prediction{
      name, unit, mean,
      fmt::format("{} to {}", rounded((mean - kZ95 * sd) * shown.scale, kDigits),
                  rounded((mean + kZ95 * sd) * shown.scale, kDigits))};
  std::optional<ObjectiveValue> verified;
  const json verification = optimum.value("verification", json::object());
  if (verification.value("status", std::string()) == "done") {
    const json& c = verification.at("comparison").at(name);
    const double simulated = c.at("simulated").is_null() ? NAN : c.at("simulated").get<double>();
    const int n = c.value("simulated_n", 1);
    const json half = c.value("simulated_interval_95", json());
    verified = ObjectiveValue{
        name, unit, simulated,
        n >= 2 && half.is_number()
            ? fmt::format("± {} ({} beds)", rounded(half.get<double>() * shown.scale, kDigits), n)
            : "(one run)"};
  }
  return {prediction, verified};
}

/// The statements of an answer besides the settings and the prediction, which the table shows.
std::vector<AnswerStatement> other_statements(const Answer& answer) {
  std::vector<AnswerStatement> kept;
  for (const AnswerStatement& s : answer.statements) {
    if (s.label == "recommended settings" || s.label.rfind("predicted ", 0) == 0) continue;
    kept.push_back(s);
  }
  return kept;
}

std::string warnings_text(const Answer& answer) {
  std::string text;
  for (const std::string& w : answer.warnings) text += (text.empty() ? "" : "; ") + w;
  return text.empty() ? "none" : text;
}

ComparisonSection optimum_section(const CampaignFiles& first, const CampaignFiles& second) {
  ComparisonSection section{"Optimum", {}};
  const std::optional<json> optimum_a = optional_json(first.directory / "optimum.json");
  const std::optional<json> optimum_b = optional_json(second.directory / "optimum.json");
  if (!optimum_a && !optimum_b) {
    section.blocks.push_back(ComparisonNotice{
        "neither store has an optimum.json (no [optimize] objective, or the analysis did not "
        "run)"});
    return section;
  }
  for (const CampaignFiles* files : {&first, &second}) {
    if (!fs::exists(files->directory / "optimum.json")) {
      section.blocks.push_back(ComparisonNotice{fmt::format(
          "{} has no optimum.json (no [optimize] objective, or the analysis did not run)",
          files->directory.string())});
    }
  }
  std::optional<Answer> answer_a, answer_b;
  try {
    if (optimum_a) answer_a = compose_answer(*optimum_a);
    if (optimum_b) answer_b = compose_answer(*optimum_b);
  } catch (const json::exception& malformed) {
    throw ReportError(fmt::format("optimum.json of {} or {} is malformed: {}",
                                  first.directory.string(), second.directory.string(),
                                  malformed.what()));
  }
  ComparisonTable table{
      "", {"", "A", "A 95 %", "B", "B 95 %", "B − A"}, {}, {ColumnAlignment::left}};
  for (const std::string& key : factor_keys(first, second)) {
    const AnswerSetting* a = answer_a ? find_setting(*answer_a, key) : nullptr;
    const AnswerSetting* b = answer_b ? find_setting(*answer_b, key) : nullptr;
    table.rows.push_back(
        {key, a ? setting_text(*a) : kMissing, a ? interval_text(*a) : kMissing,
         b ? setting_text(*b) : kMissing, b ? interval_text(*b) : kMissing,
         a && b && a->unit == b->unit ? difference_text(b->value - a->value, a->unit) : kMissing});
  }
  const auto values = [](const std::optional<json>& optimum) {
    return optimum ? objective_values(*optimum)
                   : std::pair<std::optional<ObjectiveValue>, std::optional<ObjectiveValue>>{};
  };
  const auto [predicted_a, verified_a] = values(optimum_a);
  const auto [predicted_b, verified_b] = values(optimum_b);
  const auto objective_row = [&table](const std::string& what,
                                      const std::optional<ObjectiveValue>& a,
                                      const std::optional<ObjectiveValue>& b) {
    const ObjectiveValue& any = a ? *a : *b;
    const auto shown = [](const std::optional<ObjectiveValue>& v) {
      return v ? quantity(v->value, v->si_unit, kDigits) : std::string(kMissing);
    };
    const bool same = a && b && a->name == b->name && a->si_unit == b->si_unit;
    const DisplayUnit unit = display_unit(any.si_unit);
    table.rows.push_back(
        {what + " " + any.name, shown(a), a ? a->spread : kMissing, shown(b),
         b ? b->spread : kMissing,
         same ? difference_text((b->value - a->value) * unit.scale, unit.unit) : kMissing});
  };
  if (predicted_a && predicted_b && predicted_a->name != predicted_b->name) {
    objective_row("predicted", predicted_a, std::nullopt);
    objective_row("predicted", std::nullopt, predicted_b);
  } else if (predicted_a || predicted_b) {
    objective_row("predicted", predicted_a, predicted_b);
  }
  if (verified_a || verified_b) {
    if (verified_a && verified_b && verified_a->name != verified_b->name) {
      objective_row("verified", verified_a, std::nullopt);
      objective_row("verified", std::nullopt, verified_b);
    } else {
      objective_row("verified", verified_a, verified_b);
    }
  }
  section.blocks.push_back(table);
  section.blocks.push_back(ComparisonParagraph{
      "The 95 % intervals: of the optimum's location for a setting, of one run for the "
      "prediction, of the mean over the replicate beds for the verification."});

  ComparisonStatements statements;
  const std::vector<AnswerStatement> sa =
      answer_a ? other_statements(*answer_a) : std::vector<AnswerStatement>{};
  const std::vector<AnswerStatement> sb =
      answer_b ? other_statements(*answer_b) : std::vector<AnswerStatement>{};
  const auto said = [](const std::vector<AnswerStatement>& list, const std::string& label) {
    const auto it = std::find_if(list.begin(), list.end(),
                                 [&label](const AnswerStatement& s) { return s.label == label; });
    return it == list.end() ? std::string(kMissing) : it->text;
  };
  for (const AnswerStatement& s : sa)
    statements.pairs.push_back({s.label, s.text, said(sb, s.label)});
  for (const AnswerStatement& s : sb) {
    if (said(sa, s.label) == kMissing) statements.pairs.push_back({s.label, kMissing, s.text});
  }
  statements.pairs.push_back({"warnings", answer_a ? warnings_text(*answer_a) : kMissing,
                              answer_b ? warnings_text(*answer_b) : kMissing});
  section.blocks.push_back(statements);
  return section;
}

// ---- the responses at shared points -----------------------------------------------------------

std::string verdict_text(const ResponsePair& p) {
  if (!std::isfinite(p.difference)) return "no result";
  switch (p.verdict) {
    case NoiseVerdict::beyond:
      return "yes";
    case NoiseVerdict::within:
      return "no";
    case NoiseVerdict::unknown:
      break;
  }
  return "unknown";
}

/// "1234 ± 12": a mean and the sd over the replicate beds, in the display unit; the mean alone
/// without replicates.
std::string mean_and_spread(double mean, double sd, const DisplayUnit& unit) {
  if (!std::isfinite(mean)) return kMissing;
  const std::string shown = rounded(mean * unit.scale, kMeanDigits);
  return std::isfinite(sd) ? shown + " ± " + rounded(sd * unit.scale, kSpreadDigits) : shown;
}

std::string point_ids(const SharedPoint& p) {
  return p.first_id == p.second_id ? std::to_string(p.first_id)
                                   : fmt::format("{} / {}", p.first_id, p.second_id);
}

std::optional<csv::CsvFile> points_table(const CampaignFiles& files) {
  const fs::path file = files.directory / "points.csv";
  if (!fs::exists(file)) return std::nullopt;
  try {
    return csv::CsvFile::read(file);
  } catch (const std::runtime_error& unreadable) {
    throw ReportError(unreadable.what());
  }
}

/// The responses of both stores, in the first's order, with the first's units.
struct CommonResponse {
  std::string name;
  DisplayUnit unit;
};

ComparisonSection shared_points_section(const CampaignFiles& first, const CampaignFiles& second) {
  ComparisonSection section{"Responses at shared points", {}};
  std::vector<std::string> factors;
  for (const CampaignFactor& f : first.factors) factors.push_back(f.key);
  const bool same_factors =
      first.factors.size() == second.factors.size() &&
      std::all_of(factors.begin(), factors.end(),
                  [&second](const std::string& key) { return find_factor(second, key); });
  if (!same_factors) {
    section.blocks.push_back(ComparisonNotice{
        "the campaigns vary different factors, so no point of one is a point of the other"});
    return section;
  }
  const std::optional<csv::CsvFile> points_a = points_table(first);
  const std::optional<csv::CsvFile> points_b = points_table(second);
  if (!points_a || !points_b) {
    section.blocks.push_back(ComparisonNotice{fmt::format(
        "{} has no points.csv (a store written before it): the responses are not compared",
        (points_a ? second : first).directory.string())});
    return section;
  }
  const std::vector<SharedPoint> shared = shared_points(*points_a, *points_b, factors);
  if (shared.empty()) {
    section.blocks.push_back(ComparisonNotice{fmt::format(
        "no point of A ({} points) is at the setting of a point of B ({} points): the designs "
        "differ (another seed, other ranges or another design method), so there is nothing to "
        "compare point by point; compare the optima above",
        points_a->rows(), points_b->rows())});
    return section;
  }
  section.blocks.push_back(ComparisonParagraph{fmt::format(
      "{} of A's {} points and of B's {} are at the same setting of every factor (to a relative "
      "{:g}). Each cell is the mean over the point's replicate beds ± their standard deviation; "
      "B − A is the difference of the means, beyond the noise when it exceeds {:g} √(se_A² + "
      "se_B²), se the standard error of a mean (about 1 in 20 differences of pure noise does).",
      shared.size(), points_a->rows(), points_b->rows(), kSameSettingTolerance, kNoiseMultiple)});

  std::vector<CommonResponse> responses;
  std::vector<std::string> only_one;
  for (std::size_t k = 0; k < first.responses.size(); ++k) {
    const std::string& name = first.responses[k];
    const bool in_both = std::find(second.responses.begin(), second.responses.end(), name) !=
                             second.responses.end() &&
                         points_a->has_column(name + "_mean") &&
                         points_b->has_column(name + "_mean");
    if (in_both) {
      responses.push_back({name, first.response_unit(k)});
    } else {
      only_one.push_back(name);
    }
  }
  for (const std::string& name : second.responses) {
    if (std::find(first.responses.begin(), first.responses.end(), name) == first.responses.end())
      only_one.push_back(name);
  }
  // The objectives first: what the campaigns were run to find out.
  for (const CampaignIntent* intent : {&second.intent, &first.intent}) {
    const auto objective =
        std::find_if(responses.begin(), responses.end(), [intent](const CommonResponse& r) {
          return intent->objective && r.name == *intent->objective;
        });
    if (objective != responses.end()) std::rotate(responses.begin(), objective, objective + 1);
  }

  ComparisonTable summary{
      "",
      {"response", "points", "beyond the noise", "mean B − A", "smallest B − A", "largest B − A"},
      {},
      {ColumnAlignment::left}};
  std::vector<ComparisonTable> details;
  std::vector<std::string> equal;
  for (const CommonResponse& response : responses) {
    std::size_t compared = 0, beyond = 0, unknown = 0;
    double sum = 0.0, smallest = INFINITY, largest = -INFINITY;
    bool all_equal = true;
    ComparisonTable detail{
        labelled(response.name, response.unit), {"point"}, {}, {ColumnAlignment::left}};
    for (std::size_t j = 0; j < first.factors.size(); ++j) {
      detail.header.push_back(labelled(first.factors[j].key, first.factor_unit(j)));
    }
    for (const char* h : {"A mean ± sd", "B mean ± sd", "B − A", "beyond the noise"}) {
      detail.header.push_back(h);
    }
    for (const SharedPoint& point : shared) {
      const ResponsePair p = response_pair(*points_a, *points_b, point, response.name);
      std::vector<std::string> row{point_ids(point)};
      for (std::size_t j = 0; j < first.factors.size(); ++j) {
        row.push_back(rounded(
            points_a->number(point.first_row, first.factors[j].key) * first.factor_unit(j).scale,
            kMeanDigits));
      }
      row.push_back(mean_and_spread(p.first_mean, p.first_sd, response.unit));
      row.push_back(mean_and_spread(p.second_mean, p.second_sd, response.unit));
      row.push_back(difference_text(p.difference * response.unit.scale, "", kDigits));
      row.push_back(verdict_text(p));
      detail.rows.push_back(row);
      if (!std::isfinite(p.difference)) continue;
      ++compared;
      beyond += p.verdict == NoiseVerdict::beyond ? 1 : 0;
      unknown += p.verdict == NoiseVerdict::unknown ? 1 : 0;
      sum += p.difference;
      smallest = std::min(smallest, p.difference);
      largest = std::max(largest, p.difference);
      all_equal = all_equal && p.difference == 0.0;
    }
    const double scale = response.unit.scale;
    summary.rows.push_back(
        {labelled(response.name, response.unit), std::to_string(compared),
         unknown == compared && compared > 0 ? "unknown (fewer than 2 beds per point)"
                                             : fmt::format("{} of {}", beyond, compared - unknown),
         compared ? difference_text(sum / static_cast<double>(compared) * scale, "") : kMissing,
         compared ? difference_text(smallest * scale, "") : kMissing,
         compared ? difference_text(largest * scale, "") : kMissing});
    if (compared > 0 && all_equal) {
      equal.push_back(response.name);
    } else {
      details.push_back(std::move(detail));
    }
  }
  section.blocks.push_back(summary);
  if (!equal.empty()) {
    std::string names;
    for (const std::string& n : equal) names += (names.empty() ? "" : ", ") + n;
    section.blocks.push_back(ComparisonParagraph{
        fmt::format("Equal at every shared point, so not listed point by point: {}.", names)});
  }
  if (!only_one.empty()) {
    std::string names;
    for (const std::string& n : only_one) names += (names.empty() ? "" : ", ") + n;
    section.blocks.push_back(
        ComparisonNotice{fmt::format("responses only one store has, not compared: {}", names)});
  }
  for (ComparisonTable& d : details) section.blocks.push_back(std::move(d));
  return section;
}

}  // namespace

std::vector<ComparisonSection> campaign_sections(const CampaignFiles& first,
                                                 const CampaignFiles& second) {
  return {design_section(first, second), optimum_section(first, second),
          shared_points_section(first, second)};
}

}  // namespace dmls::reports
